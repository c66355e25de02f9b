#!/usr/bin/env bash
# Set-up, build and every test: a Release build, then the tests that can run under the sanitizers
# in an AddressSanitizer + UndefinedBehaviorSanitizer build. Each phase prints its wall time.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
source scripts/build_env.sh
jobs=$(nproc)
phase_start=$SECONDS
phase() { echo "== $1 ($((SECONDS - phase_start)) s so far)"; }

phase "Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${TDBN_CMAKE_LAUNCHER[@]}"
cmake --build build -j "$jobs"
phase "Release tests"
(cd build && ctest --output-on-failure -j "$jobs")

phase "ASan + UBSan build"
# Without the benchmarks (never run here), at -O1 (what the sanitizers recommend: a third less
# compile time than -O2) with line tables only (-g1: stack traces keep their files and lines).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTDBN_SANITIZE=ON -DTDBN_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -g1 -DNDEBUG" "${TDBN_CMAKE_LAUNCHER[@]}"
cmake --build build-asan -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Mesa's OSMesa/llvmpipe keeps allocations for the life of the process: not ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"

phase "ASan + UBSan tests"
(cd build-asan && ctest --output-on-failure -j "$jobs" -LE no-sanitizer)
phase "done"
