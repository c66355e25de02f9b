#!/bin/sh
# `tdbn train` progress when stderr is not a terminal: plain lines (no carriage return) naming the
# stage and the epoch of its total, with the error, each stage's first and last epoch among them;
# --quiet writes none.
set -u
# Arguments: tdbn, the fixtures folder, the build's CMU folder (TDBN_CMU_DIR in the environment
# replaces it). TDBN_REQUIRE_DATA=1: missing data fails instead of skipping.
tdbn="$1"; fixtures="$2"; cmu="${TDBN_CMU_DIR:-$3}"
if [ ! -f "$cmu/35/35.asf" ]; then
    if [ "${TDBN_REQUIRE_DATA:-0}" = 1 ]; then echo "FAIL: $cmu/35/35.asf not found and TDBN_REQUIRE_DATA=1"; exit 1; fi
    echo "progress_lines: $cmu/35/35.asf not found; skipped (TDBN_REQUIRE_DATA=1 makes this a failure)"; exit 0
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
train() {
    "$tdbn" train --config "$fixtures/quick.json" --data "$cmu/35" --gait walk=35_01.amc \
        --gait run=35_17.amc --held-out walk=35_06.amc --out "$tmp/m.tdbn" --force "$@"
}
train > "$tmp/out.txt" 2> "$tmp/err.txt" || { cat "$tmp/err.txt"; fail "train"; }
grep -q "wrote $tmp/m.tdbn" "$tmp/out.txt" || fail "no summary on stdout: $(cat "$tmp/out.txt")"
if tr -d '\n' < "$tmp/err.txt" | grep -q "$(printf '\r')"; then fail "carriage return in non-terminal output"; fi
grep -q "^layer 1 (5 RBMs)  epoch  1/20  recon error [0-9.]* (mean)  ~[0-9.]* \(s\|min\).* left in layer 1$" "$tmp/err.txt" ||
    fail "no first layer-1 line: $(cat "$tmp/err.txt")"
grep -q "^layer 1 (5 RBMs)  epoch 20/20  recon error [0-9.]* (mean)$" "$tmp/err.txt" || fail "no last layer-1 line: $(cat "$tmp/err.txt")"
grep -q "^layer 2 (temporal)  epoch 1/5  prediction error [0-9.]*  ~.* left in layer 2$" "$tmp/err.txt" ||
    fail "no first layer-2 line: $(cat "$tmp/err.txt")"
grep -q "^layer 2 (temporal)  epoch 5/5  prediction error [0-9.]*$" "$tmp/err.txt" || fail "no last layer-2 line: $(cat "$tmp/err.txt")"
# The lines come in order: layer 1's epochs rising, then layer 2's.
awk '/^layer 1/ { split($6, e, "/"); if (seen2 || e[1] + 0 <= last1) bad = 1; last1 = e[1] + 0 }
     /^layer 2/ { split($5, e, "/"); if (e[1] + 0 <= last2) bad = 1; last2 = e[1] + 0; seen2 = 1 }
     END { exit bad || !seen2 }' "$tmp/err.txt" || fail "progress lines out of order: $(cat "$tmp/err.txt")"
train --quiet > /dev/null 2> "$tmp/quiet.txt" || fail "train --quiet"
if grep -v "^tdbn: warning: " "$tmp/quiet.txt" | grep -q "epoch"; then fail "--quiet printed progress: $(cat "$tmp/quiet.txt")"; fi
# Twenty and five epochs find no cycle: the model stands still under both gaits, and says so
# (warnings are not progress: --quiet keeps them).
for gait in walk run; do
    grep -q "^tdbn: warning: under '$gait' the model stands still" "$tmp/quiet.txt" ||
        fail "no warning that $gait stands still: $(cat "$tmp/quiet.txt")"
done
# On 525 frames, fewer than the reference split's, its temporal layer made fewer updates than the
# paper's: the warning does not suggest fewer.
if grep -q "samples_per_epoch" "$tmp/quiet.txt"; then
    fail "the warning suggests fewer updates on small data: $(cat "$tmp/quiet.txt")"
fi
echo "progress_lines: ok"
