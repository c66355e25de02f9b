# Benchmarks: print JSON figures; run by hand or by scripts/bench.sh, never as timed tests.
file(GLOB TDBN_BENCH_SOURCES CONFIGURE_DEPENDS *.cpp)
foreach(src ${TDBN_BENCH_SOURCES})
  get_filename_component(name ${src} NAME_WE)
  add_executable(${name} ${src})
  target_link_libraries(${name} PRIVATE tdbn::lab)
  target_compile_definitions(${name} PRIVATE TDBN_CMU_DIR_DEFAULT="${TDBN_CMU_DIR}" TDBN_BANDAI_DIR_DEFAULT="${TDBN_BANDAI_DIR}" TDBN_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
endforeach()
# The generator benchmark counts heap allocations with the tests' malloc-level counter.
tdbn_count_allocations(bench_generator)
