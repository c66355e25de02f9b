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
# Each run's training shows its progress (stderr is not a terminal here: plain lines), and after
# the first run the time left in the whole experiment.
grep -q "^run 1/5 original_seed1  layer 1 (5 RBMs)  epoch 20/20  recon error [0-9.]* (mean)$" "$out/log.txt" || fail "no progress line of run 1: $(head -20 "$out/log.txt")"
grep -q "^run 5/5 original_root_motion_seed1  layer 2 (temporal)  epoch 1/5  prediction error [0-9.]*  ~.* left in the experiment$" "$out/log.txt" || fail "no progress line of run 5: $(cat "$out/log.txt")"
for f in report.md summary.json runs.csv table1.csv fig6_rbm_training.png fig7_top_layer_training.png \
         fig8_rhand_rz_transition.png channels_original.png channels_rs.png curves/original_seed1.csv; do
    [ -s "$out/r/$f" ] || fail "missing $f"
done
grep -q "^| \*\*mean\*\* | 0\.0[0-9]* | 0.02313 |" "$out/r/report.md" || fail "Table 1 mean row with the paper's value"
# Table 1's numbers are the run's: each variant's mean (printed to 5 decimals) is the mean of its
# 11 channels in table1.csv (6 significant digits), every channel row matches table1.csv, and the
# training data's mean is the mean of its column. The generated motion moves (mean above zero)
# and is smoother than the capture it learned from (mean below the training data's, as the
# report says of mean-field steps).
awk -F, 'NR == FNR { if (FNR > 1) { sum[$1] += $4; n[$1]++; v[$1 "|" $3] = $4 }; next }
    /^\| channel \| training data \| paper original/ { in_table = 1; next }
    in_table && /^\|---/ { next }
    in_table {
        split($0, f, "|")
        name = f[2]; gsub(/[ *]/, "", name)
        data = f[3] + 0
        if (name != "mean") { data_sum += data; ++data_rows }
        split("original r s rs", variant, " ")
        for (i = 1; i <= 4; ++i) {
            split(f[3 + 2 * i], cell, " "); ours = cell[1] + 0
            want = name == "mean" ? (n[variant[i]] ? sum[variant[i]] / n[variant[i]] : -1) : v[variant[i] "|" name]
            if (want == "" || ours - want > 6e-6 || want - ours > 6e-6) {
                printf "%s %s: the report has %s, table1.csv gives %s\n", variant[i], name, ours, want; bad = 1
            }
            if (name == "mean" && !(ours > 0 && ours < data)) {
                printf "%s: mean %s outside (0, %s), the training data'\''s\n", variant[i], ours, data; bad = 1
            }
        }
        if (name == "mean") {
            if (data_rows != 11 || data - data_sum / data_rows > 1e-5 || data_sum / data_rows - data > 1e-5) {
                printf "training data mean %s is not the mean of its %d channel rows\n", data, data_rows; bad = 1
            }
            for (i = 1; i <= 4; ++i) if (n[variant[i]] != 11) { printf "table1.csv: %d rows for %s\n", n[variant[i]], variant[i]; bad = 1 }
            found = 1; exit
        }
    }
    END { if (!found) { print "no Table 1 mean row"; bad = 1 }; exit bad }' "$out/r/table1.csv" "$out/r/report.md" \
    || fail "Table 1 in report.md does not hold the run's numbers"
grep -q "Responsiveness" "$out/r/report.md" || fail "responsiveness section"
grep -q "Tables 2 and 3" "$out/r/report.md" || fail "cost section"
grep -q "^| training data, in place | [0-9]" "$out/r/report.md" || fail "foot skating section"
grep -q "^| original + root motion | [0-9.]* ± [0-9.]* | [0-9.]* ± " "$out/r/report.md" || fail "root-motion section"
grep -q '"root_motion"' "$out/r/summary.json" || fail "root-motion figures in summary.json"
# On the ground: every run placed by locomotion has its figures; the in-place runs, which travel
# by their feet, skate no more than the data (the smoke's few epochs give a poor root-motion
# model, whose planted feet the body outruns); every turn of a model that walks (0.3 m/s or more:
# the smoke's in-place models barely leave the spot, so their direction of travel is noise, and
# tests/integration/test_locomotion_feet.cpp turns the bundled ones) within 5 degrees of a quarter
# turn.
grep -q "^## On the ground" "$out/r/report.md" || fail "on-the-ground section"
python3 - "$out/r/summary.json" <<'PY' || fail "on-the-ground figures in summary.json"
import json, sys
s = json.load(open(sys.argv[1]))
data = s["data"]["foot_skating_m_s"]
walkers = 0
for run in s["runs"]:
    assert run["ground_foot_skating_m_s"] is not None, run
    assert run["root_motion"] or run["ground_foot_skating_m_s"] <= data, run
    assert run["turn_error_deg"] is not None, run
    if run["ground_speed_walk_m_s"] >= 0.3:
        walkers += 1
        assert run["turn_error_deg"] <= 5, run
    # Heights less the 3 cm a CMU toe joint stands above the floor: with the whole foot on the
    # floor the toe tip touches it and the toe joint is 0-3 cm above, never under it.
    assert run["ground_toe_lowest_cm"] >= -3, run
assert walkers >= 1, "no run walks: the turn is not measured"
PY
[ -s "$out/r/models/original_root_motion_seed1.tdbn" ] || fail "missing the root-motion model"
[ "$(wc -l < "$out/r/runs.csv")" -eq 6 ] || fail "runs.csv should have a header, 4 runs in place and 1 with root motion"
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
