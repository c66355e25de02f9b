cmake_minimum_required(VERSION 3.25)
project(tdbn VERSION 0.1.0 LANGUAGES CXX)

# Temporal Deep Belief Network gait synthesis: engine library, `tdbn` CLI, viewer, tests.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(TDBN_WERROR "Treat warnings as errors on project targets" ON)
option(TDBN_SANITIZE "Build with AddressSanitizer + UndefinedBehaviorSanitizer" OFF)
option(TDBN_FUZZ "Build libFuzzer targets (needs clang)" OFF)
option(TDBN_BUILD_TESTS "Build the tests" ON)
option(TDBN_BUILD_BENCH "Build the benchmarks (bench/)" ${TDBN_BUILD_TESTS})
option(TDBN_BUILD_VIEWER "Build tdbn-viewer (GLFW, OpenGL, Dear ImGui, OSMesa)" ON)
set(TDBN_ARCH "x86-64-v3" CACHE STRING "Value for -march (empty: compiler default). Models are byte-reproducible for one value.")
set(TDBN_CMU_DIR "${PROJECT_SOURCE_DIR}/../shared/data/cmu" CACHE PATH "CMU data used by tests and benchmarks when present")
set(TDBN_BANDAI_DIR "${PROJECT_SOURCE_DIR}/../shared/data/bandai" CACHE PATH
    "Bandai Namco locomotion BVH used by tests and benchmarks when present")

find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(nlohmann_json 3 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)
find_package(PkgConfig REQUIRED)
# Debian's compiled stb (PNG writing, glyphs): link it; never define the implementation macros.
pkg_check_modules(STB REQUIRED IMPORTED_TARGET GLOBAL stb)

# Flags shared by every target of ours.
add_library(tdbn_options INTERFACE)
# GCC 12 warns falsely inside std::string's inlined copies (PR 105329, 105651), more often with the
# precompiled headers' inlining: -Wrestrict, -Wstringop-overflow and -Warray-bounds are off for GCC.
target_compile_options(tdbn_options INTERFACE -Wall -Wextra -Wpedantic -Wshadow -Wno-unused-parameter
  $<$<CXX_COMPILER_ID:GNU>:-Wno-restrict -Wno-stringop-overflow -Wno-array-bounds>)
if(TDBN_WERROR)
  target_compile_options(tdbn_options INTERFACE -Werror)
endif()
if(TDBN_ARCH)
  target_compile_options(tdbn_options INTERFACE -march=${TDBN_ARCH})
endif()
# Same code generation on every run: no fast-math; contractions left to FMA as -march allows.
if(TDBN_FUZZ)
  target_compile_options(tdbn_options INTERFACE -fsanitize=fuzzer-no-link,address,undefined -fno-omit-frame-pointer)
  target_link_options(tdbn_options INTERFACE -fsanitize=address,undefined)
endif()
if(TDBN_SANITIZE)
  # UBSan without its null, alignment and pointer-overflow checks: on Eigen's inlined loops they
  # cost a third of the pass's compile time (models/top_layer.cpp: 24.4 s of CPU with them, 15.0 s
  # without), and a null or misaligned access that faults is reported by ASan's SEGV handler.
  target_compile_options(tdbn_options INTERFACE -fsanitize=address,undefined
    -fno-sanitize=null,alignment,pointer-overflow -fno-omit-frame-pointer -fno-sanitize-recover=all
    # GCC's flow analysis gives false positives inside libstdc++ under the sanitizers.
    $<$<CXX_COMPILER_ID:GNU>:-Wno-maybe-uninitialized>)
  target_link_options(tdbn_options INTERFACE -fsanitize=address,undefined)
endif()

# Links the malloc-level allocation counter (support/allocation_counter.h) into `target`: calls to
# the malloc family from the target's objects and static libraries go through the counter.
# Precompiles the third-party and standard headers that nearly every source includes (Eigen's core,
# nlohmann_json, the common standard headers) for `target`, plus any headers given after it.
option(TDBN_PCH "Precompile the common third-party headers of each target" ON)
function(tdbn_precompile_common_headers target)
  if(TDBN_PCH)
    target_precompile_headers(${target} PRIVATE <Eigen/Core> <nlohmann/json.hpp> <algorithm> <cmath>
                              <cstdio> <filesystem> <string> <string_view> <vector> ${ARGN})
  endif()
endfunction()

function(tdbn_count_allocations target)
  target_sources(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests/support/allocation_counter.cpp)
  target_include_directories(${target} PRIVATE ${PROJECT_SOURCE_DIR}/tests)
  target_link_options(${target} PRIVATE
    "LINKER:--wrap=malloc,--wrap=calloc,--wrap=realloc,--wrap=aligned_alloc,--wrap=posix_memalign")
endfunction()

# `apps`: the two tools alone (what scripts/run.sh builds), without the tests and benchmarks.
add_custom_target(apps)
add_subdirectory(engine)
add_subdirectory(cli)
add_dependencies(apps tdbn)

if(TDBN_BUILD_VIEWER AND EXISTS "${PROJECT_SOURCE_DIR}/viewer/CMakeLists.txt")
  add_subdirectory(viewer)
endif()

# The Python module (python/): Debian's pybind11 for /usr/bin/python3; not in the sanitizer or fuzz
# builds (a Python process does not load the sanitizer runtimes).
if(NOT DEFINED Python_EXECUTABLE AND EXISTS /usr/bin/python3)
  set(Python_EXECUTABLE /usr/bin/python3)
endif()
find_package(Python 3 COMPONENTS Interpreter Development.Module QUIET)
if(Python_FOUND)
  set(PYBIND11_FINDPYTHON ON)
  find_package(pybind11 2.6 CONFIG QUIET)
endif()
if(pybind11_FOUND AND NOT TDBN_SANITIZE AND NOT TDBN_FUZZ)
  set(TDBN_PYTHON_DEFAULT ON)
else()
  set(TDBN_PYTHON_DEFAULT OFF)
endif()
option(TDBN_BUILD_PYTHON "Build the tdbn Python module (pybind11-dev, python3-dev)" ${TDBN_PYTHON_DEFAULT})
if(TDBN_BUILD_PYTHON)
  if(NOT pybind11_FOUND)
    message(FATAL_ERROR "TDBN_BUILD_PYTHON needs pybind11-dev and python3-dev (run scripts/setup.sh)")
  endif()
  # The module is a shared object: the engine's static libraries go into it.
  set_target_properties(tdbn_runtime tdbn_lab PROPERTIES POSITION_INDEPENDENT_CODE ON)
  # GCC 12 false positives in std::string's inlined copies when compiled position-independent
  # (the family of PR 105329).
  target_compile_options(tdbn_runtime PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  target_compile_options(tdbn_lab PRIVATE $<$<CXX_COMPILER_ID:GNU>:-Wno-array-bounds>)
  add_subdirectory(python)
endif()

include(cmake/install.cmake)

if(TDBN_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(TDBN_BUILD_BENCH)
  add_subdirectory(bench)
endif()

if(TDBN_FUZZ)
  add_subdirectory(tests/fuzz)
endif()

find_program(CLANG_FORMAT NAMES clang-format-14 clang-format)
if(CLANG_FORMAT)
  file(GLOB_RECURSE TDBN_FORMAT_SOURCES CONFIGURE_DEPENDS
       ${PROJECT_SOURCE_DIR}/engine/*.cpp ${PROJECT_SOURCE_DIR}/engine/*.h
       ${PROJECT_SOURCE_DIR}/cli/*.cpp ${PROJECT_SOURCE_DIR}/cli/*.h
       ${PROJECT_SOURCE_DIR}/viewer/*.cpp ${PROJECT_SOURCE_DIR}/viewer/*.h
       ${PROJECT_SOURCE_DIR}/tests/*.cpp ${PROJECT_SOURCE_DIR}/tests/*.h)
  add_custom_target(format COMMAND ${CLANG_FORMAT} -i ${TDBN_FORMAT_SOURCES} COMMENT "clang-format")
endif()
