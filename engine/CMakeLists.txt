# tdbn::engine — motion I/O, kinematics, features, models, synthesis, metrics, evaluation, analysis.
# Depends on Eigen and nlohmann_json only; never on GL, GLFW or ImGui (a test checks).
file(GLOB TDBN_ENGINE_SOURCES CONFIGURE_DEPENDS
     core/*.cpp mocap/*.cpp features/*.cpp models/*.cpp gait/*.cpp synthesis/*.cpp metrics/*.cpp evaluation/*.cpp
     analysis/*.cpp)
add_library(tdbn_engine STATIC ${TDBN_ENGINE_SOURCES})
add_library(tdbn::engine ALIAS tdbn_engine)
# Rng::normals takes square roots a block at a time: without errno, the compiler uses vector square
# roots, which round exactly as the scalar ones (the same numbers).
set_source_files_properties(core/random.cpp PROPERTIES COMPILE_OPTIONS -fno-math-errno)
target_include_directories(tdbn_engine PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
# tdbn_options is public: users share inline Eigen code, so arch and sanitizer flags must match.
target_link_libraries(tdbn_engine PUBLIC Eigen3::Eigen nlohmann_json::nlohmann_json Threads::Threads tdbn_options)
target_compile_definitions(tdbn_engine PUBLIC EIGEN_MPL2_ONLY)
