# Two libraries, one way (docs/architecture.md; tests/engine_boundaries.cmake checks the includes):
#   tdbn::runtime  core, mocap, features, models, gait, synthesis: read motion and models, train,
#                  step a generator. What a game or another program links.
#   tdbn::lab      metrics, analysis, evaluation: the research code (measure, recognise, analyse
#                  clips, run the paper's experiment and write its report). Links the runtime.
# Both depend on Eigen and nlohmann_json only; never on GL, GLFW or ImGui (a test checks).
file(GLOB TDBN_RUNTIME_SOURCES CONFIGURE_DEPENDS
     core/*.cpp mocap/*.cpp features/*.cpp models/*.cpp gait/*.cpp synthesis/*.cpp)
file(GLOB TDBN_LAB_SOURCES CONFIGURE_DEPENDS metrics/*.cpp analysis/*.cpp evaluation/*.cpp)

add_library(tdbn_runtime STATIC ${TDBN_RUNTIME_SOURCES})
add_library(tdbn::runtime ALIAS tdbn_runtime)
# Rng::normals takes square roots a block at a time: without errno, the compiler uses vector square
# roots, which round exactly as the scalar ones (the same numbers).
set_source_files_properties(core/random.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno
                                                  SKIP_PRECOMPILE_HEADERS ON)
target_include_directories(tdbn_runtime PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}>
                           $<INSTALL_INTERFACE:include/tdbn> $<INSTALL_INTERFACE:include>)
# tdbn_options is public: users share inline Eigen code, so arch and sanitizer flags must match.
# Installed (cmake/install.cmake), users get the -march the libraries were built with, not our
# warning flags.
target_link_libraries(tdbn_runtime PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads
                                          $<BUILD_INTERFACE:tdbn_options>)
if(TDBN_ARCH)
  target_compile_options(tdbn_runtime INTERFACE $<INSTALL_INTERFACE:-march=${TDBN_ARCH}>)
endif()
target_compile_definitions(tdbn_runtime PUBLIC EIGEN_MPL2_ONLY)

add_library(tdbn_lab STATIC ${TDBN_LAB_SOURCES})
add_library(tdbn::lab ALIAS tdbn_lab)
target_link_libraries(tdbn_lab PUBLIC tdbn_runtime)

# The heavy third-party headers, parsed once per target instead of once per source.
tdbn_precompile_common_headers(tdbn_runtime)
tdbn_precompile_common_headers(tdbn_lab)
