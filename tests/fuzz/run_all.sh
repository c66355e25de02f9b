#!/bin/sh
# Runs the libFuzzer targets one after another, each in one process, for RUNS executions or
# SECONDS seconds, whichever comes first, on a seed corpus of real files read in place: the
# fixtures and tests/fuzz/corpus, small models of each kind that make_seed_models writes to WORK
# (fuzz_model_step also the bundled models), and the CMU skeletons when the data is there (never
# copied into the repository). New inputs go to WORK/<target> (outside the repository);
# findings to WORK/<target>-crash-*.
# Usage: tests/fuzz/run_all.sh BUILD_FUZZ_DIR [RUNS] [SECONDS] [WORK]
set -eu
build="$1"; runs="${2:-1000000}"; seconds="${3:-600}"; work="${4:-/tmp/tdbn-fuzz}"
src="$(cd "$(dirname "$0")/../.." && pwd)"
cmu="${TDBN_CMU_DIR:-$src/../shared/data/cmu}"
mkdir -p "$work/asf" "$work/amc" "$work/bvh" "$work/model" "$work/model_step" "$work/config" "$work/data" "$work/seed-asf"
# The CMU skeletons as extra ASF seeds (symbolic links: the files stay where they are).
for f in "$cmu"/*/*.asf; do [ -f "$f" ] && ln -sf "$f" "$work/seed-asf/"; done
# Small models of each kind (two gaits, three in the free layer, styles with a learned turn).
mkdir -p "$work/seed-model"
"$build/tests/fuzz/make_seed_models" "$work/seed-model"
run() {  # target, seed folders...
    target="$1"; shift
    echo "== fuzz_$target"
    "$build/tests/fuzz/fuzz_$target" -runs="$runs" -max_total_time="$seconds" -print_final_stats=1 \
        -artifact_prefix="$work/$target-" "$work/$target" "$@" 2>&1 | tee "$work/$target.log" | grep -E "^(#[0-9]+ +DONE|stat::number_of_executed_units|Done|==[0-9]+==ERROR)" || true
}
run asf "$src/tests/fuzz/corpus/asf" "$src/tests/fixtures" "$work/seed-asf"
run amc "$src/tests/fuzz/corpus/amc"
run bvh "$src/tests/fuzz/corpus/bvh"
run model "$work/seed-model" "$src/tests/fixtures"
run model_step "$work/seed-model" "$src/assets/models"
run config "$src/configs" "$src/tests/fuzz/corpus/config"
run data "$src/tests/fuzz/corpus/data"
ls "$work"/*-crash-* "$work"/*-leak-* "$work"/*-timeout-* "$work"/*-oom-* 2> /dev/null && { echo "findings above"; exit 1; }
echo "no findings"
