# `tdbn`: the command-line tool (info, convert, train, generate, experiment).
file(GLOB TDBN_CLI_SOURCES CONFIGURE_DEPENDS *.cpp report/*.cpp)
add_executable(tdbn ${TDBN_CLI_SOURCES})
target_link_libraries(tdbn PRIVATE tdbn::lab CLI11::CLI11)
# PNG figures: Debian's compiled stb (link it; never define the implementation macros).
target_link_libraries(tdbn PRIVATE PkgConfig::STB)
target_include_directories(tdbn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# Every source here includes CLI11 (header-only in Debian, about 17 s of compiling each) and the
# engine's headers: built as two unity files, the tool compiles in a third of the time.
set_target_properties(tdbn PROPERTIES UNITY_BUILD ON UNITY_BUILD_BATCH_SIZE 7)
# `--model NAME` finds a bundled model beside an installed tool (core/bundled_data.h), else here.
target_compile_definitions(tdbn PRIVATE TDBN_BUILD_TREE_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
