# libFuzzer targets, one per parser. Configure with clang:
#   CXX=clang++-14 cmake -S . -B build-fuzz -DTDBN_FUZZ=ON -DTDBN_BUILD_VIEWER=OFF && cmake --build build-fuzz
#   ./build-fuzz/tests/fuzz/fuzz_asf -max_total_time=60 tests/fuzz/corpus/asf
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "TDBN_FUZZ needs clang (CXX=clang++-14)")
endif()
foreach(parser asf amc bvh)
  add_executable(fuzz_${parser} fuzz_${parser}.cpp)
  target_link_libraries(fuzz_${parser} PRIVATE tdbn::engine)
  target_compile_definitions(fuzz_${parser} PRIVATE TDBN_TEST_FIXTURES="${PROJECT_SOURCE_DIR}/tests/fixtures")
  target_link_options(fuzz_${parser} PRIVATE -fsanitize=fuzzer)
endforeach()
