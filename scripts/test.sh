#!/usr/bin/env bash
# Set-up, build and every test: a Release build, then the same tests under
# AddressSanitizer + UndefinedBehaviorSanitizer.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
jobs=$(nproc)

echo "== Release build"
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$jobs"
(cd build && ctest --output-on-failure -j "$jobs")

echo "== ASan + UBSan build"
# Without the benchmarks (never run here) and with line tables only (-g1: stack traces keep their
# files and lines; the build takes less time).
cmake -S . -B build-asan -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DTDBN_SANITIZE=ON -DTDBN_BUILD_BENCH=OFF \
    -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -g1 -DNDEBUG"
cmake --build build-asan -j "$jobs"
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Mesa's OSMesa/llvmpipe keeps allocations for the life of the process: not ours.
export LSAN_OPTIONS="suppressions=$PWD/tests/lsan.supp"

(cd build-asan && ctest --output-on-failure -j "$jobs" -LE no-sanitizer)
