# libFuzzer targets: the three motion parsers, the .tdbn model reader (fuzz_model) and a loaded
# model's generator (fuzz_model_step), the configuration reader and the command line's data
# description. Configure with clang; tests/fuzz/run_all.sh runs them all on a seed corpus.
#   CXX=clang++-14 cmake -S . -B build-fuzz -G Ninja -DTDBN_FUZZ=ON -DTDBN_BUILD_TESTS=OFF -DTDBN_BUILD_VIEWER=OFF
#   cmake --build build-fuzz -j2 && bash tests/fuzz/run_all.sh build-fuzz
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TDBN_FUZZ needs clang (CXX=clang++-14)")
endif()
foreach(target asf amc bvh model model_step config data)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_libraries(fuzz_${target} PRIVATE tdbn::lab)
  target_compile_definitions(fuzz_${target} PRIVATE TDBN_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures")
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
# Small models of every kind for fuzz_model's seed corpus (run_all.sh writes them to its work
# folder): the bundled models alone run at tens of inputs a second.
add_executable(make_seed_models make_seed_models.cpp)
target_link_libraries(make_seed_models PRIVATE tdbn::lab)
target_include_directories(make_seed_models PRIVATE ${PROJECT_SOURCE_DIR}/tests)
