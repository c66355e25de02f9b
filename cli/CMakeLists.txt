# `tdbn`: the command-line tool (info, convert, train, generate, experiment).
file(GLOB TDBN_CLI_SOURCES CONFIGURE_DEPENDS *.cpp report/*.cpp)
add_executable(tdbn ${TDBN_CLI_SOURCES})
target_link_libraries(tdbn PRIVATE tdbn::lab CLI11::CLI11)
# PNG figures: Debian's compiled stb (link it; never define the implementation macros).
target_link_libraries(tdbn PRIVATE PkgConfig::STB)
target_include_directories(tdbn PRIVATE ${CMAKE_CURRENT_SOURCE_DIR})
# The sources here but report/ include CLI11 (header-only in Debian: about 18 s of compiling at
# -O3 for each file that uses it, its inline functions compiled again in each) and the engine's
# headers: they are one unity file, so CLI11 is compiled once; report/ (PNG charts) is the other.
file(GLOB TDBN_CLI_REPORT_SOURCES CONFIGURE_DEPENDS report/*.cpp)
set(TDBN_CLI_COMMAND_SOURCES ${TDBN_CLI_SOURCES})
list(REMOVE_ITEM TDBN_CLI_COMMAND_SOURCES ${TDBN_CLI_REPORT_SOURCES})
set_source_files_properties(${TDBN_CLI_COMMAND_SOURCES} PROPERTIES UNITY_GROUP commands)
set_source_files_properties(${TDBN_CLI_REPORT_SOURCES} PROPERTIES UNITY_GROUP report)
set_target_properties(tdbn PROPERTIES UNITY_BUILD ON UNITY_BUILD_MODE GROUP)
# `--model NAME` finds a bundled model beside an installed tool (core/bundled_data.h), else here.
target_compile_definitions(tdbn PRIVATE TDBN_BUILD_TREE_MODELS_DIR="${PROJECT_SOURCE_DIR}/assets/models")
