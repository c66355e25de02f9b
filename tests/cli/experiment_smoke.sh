#!/bin/sh
# `tdbn experiment` end to end on a shortened schedule (20 + 5 epochs, one seed) on the CMU
# data: the report, its tables, figures and machine-readable copies must all appear,
# and an existing report is not overwritten without --force.
set -u
# Arguments: tdbn, the fixtures folder, the build's CMU folder (TDBN_CMU_DIR in the environment
# replaces it). TDBN_REQUIRE_DATA=1: missing data fails instead of skipping.
tdbn="$1"; fixtures="$2"; cmu="${TDBN_CMU_DIR:-$3}"
if [ ! -f "$cmu/35/35.asf" ]; then
    if [ "${TDBN_REQUIRE_DATA:-0}" = 1 ]; then echo "FAIL: $cmu/35/35.asf not found and TDBN_REQUIRE_DATA=1"; exit 1; fi
    echo "experiment_smoke: $cmu/35/35.asf not found; skipped (TDBN_REQUIRE_DATA=1 makes this a failure)"; exit 0
fi
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
"$tdbn" experiment --config "$fixtures/quick.json" --data "$cmu/35" --seeds 1 --stability-steps 600 --out "$out/r" \
    > "$out/log.txt" 2>&1 || { cat "$out/log.txt"; fail "experiment exited non-zero"; }
for f in report.md summary.json runs.csv table1.csv fig6_rbm_training.png fig7_top_layer_training.png \
         fig8_rhand_rz_transition.png channels_original.png channels_rs.png curves/original_seed1.csv; do
    [ -s "$out/r/$f" ] || fail "missing $f"
done
grep -q "^| \*\*mean\*\* | 0\.0[0-9]* | 0.02313 |" "$out/r/report.md" || fail "Table 1 mean row with the paper's value"
grep -q "Responsiveness" "$out/r/report.md" || fail "responsiveness section"
grep -q "Tables 2 and 3" "$out/r/report.md" || fail "cost section"
grep -q "^| training data, in place | [0-9]" "$out/r/report.md" || fail "foot skating section"
grep -q "^| original + root motion | [0-9.]* ± [0-9.]* | [0-9.]* ± " "$out/r/report.md" || fail "root-motion section"
grep -q '"root_motion"' "$out/r/summary.json" || fail "root-motion figures in summary.json"
[ -s "$out/r/models/original_root_motion_seed1.tdbn" ] || fail "missing the root-motion model"
[ "$(wc -l < "$out/r/runs.csv")" -eq 5 ] || fail "runs.csv should have a header and 4 runs"
# Figure 5 comes from tdbn-viewer when it is built beside tdbn.
viewer="$(dirname "$tdbn")/../viewer/tdbn-viewer"
if [ -x "$viewer" ]; then
    [ -s "$out/r/fig5_contact_sheet.png" ] || { cat "$out/log.txt"; fail "missing the contact sheet fig5_contact_sheet.png"; }
    grep -q "!\[Figure 5\](fig5_contact_sheet.png)" "$out/r/report.md" || fail "the report does not show Figure 5"
else
    grep -q "Figure 5 (the contact sheet) was not drawn" "$out/r/report.md" || fail "the report does not say why Figure 5 is missing"
fi
head -c 8 "$out/r/fig8_rhand_rz_transition.png" | od -An -c | grep -q "P   N   G" || fail "figure is not a PNG"
if "$tdbn" experiment --config "$fixtures/quick.json" --data "$cmu/35" --seeds 1 --out "$out/r" 2>/dev/null; then
    fail "overwrote a report without --force"
fi
if "$tdbn" experiment --data /nonexistent --out "$out/x" 2>"$out/err.txt"; then fail "missing data accepted"; fi
grep -q "/nonexistent/35.asf" "$out/err.txt" || fail "error does not name the file"
echo "experiment_smoke: all checks passed"
