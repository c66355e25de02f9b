#!/bin/sh
# Any data, any gaits, from the command line alone: subject 35's clips split differently and
# renamed in a folder made here (so nothing is named like the reference split), two gaits with
# new names, a seed clip other than 35_02, no held-out clips. `tdbn train` learns to switch
# between them on command, `tdbn experiment` reports on exactly that data, and the failures of
# earlier versions (a config naming only new files, empty held-out lists, another subject's
# motion on this skeleton, a missing seed clip) get clear messages.
set -u
tdbn="$1"; fixtures="$2"; cmu="$3"
fail() { echo "FAIL: $*"; exit 1; }
if [ ! -f "$cmu/35/35.asf" ]; then
    [ "${TDBN_REQUIRE_DATA:-0}" = 1 ] && fail "CMU data not found in $cmu (TDBN_REQUIRE_DATA=1)"
    echo "CMU data not found; skipped"; exit 0
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
d="$tmp/subject"; mkdir "$d"
cp "$cmu/35/35.asf" "$d/body.asf"
for pair in 03:stroll_a 05:stroll_b 04:stroll_c 18:dash_a 21:dash_b 17:dash_c; do
    cp "$cmu/35/35_${pair%%:*}.amc" "$d/${pair##*:}.amc"
done
base="--data $d --skeleton body.asf --gait stroll=stroll_a.amc,stroll_b.amc,stroll_c.amc --gait dash=dash_a.amc,dash_b.amc,dash_c.amc"
data="$base --seed-clip stroll_b.amc"

# Train with the reference schedule on the renamed data, given only options.
"$tdbn" train $data --out "$tmp/m.tdbn" --quiet > "$tmp/train.txt" 2>&1 || { cat "$tmp/train.txt"; fail "train on the described data"; }
grep -q "gaits stroll and dash" "$tmp/train.txt" || fail "train does not name the gaits: $(cat "$tmp/train.txt")"
"$tdbn" generate --model "$tmp/m.tdbn" --commands "stroll@0,dash@100,stroll@200" --steps 300 --csv "$tmp/g.csv" > /dev/null || fail "generate by the new gait names"
head -1 "$tmp/g.csv" | grep -q "^step,time_s,command.stroll,command.dash," || fail "CSV header lacks the gait columns"
# It strolls, dashes and strolls again: the model's femur swings faster (mean |step change| of
# lfemur.RX) over steps 150-199 than over 50-99 and 250-299. Read from the model's own poses
# (--no-ik): planting the feet bends the legs too, and how smoothly is test_locomotion's to judge.
"$tdbn" generate --model "$tmp/m.tdbn" --commands "stroll@0,dash@100,stroll@200" --steps 300 --no-ik --csv "$tmp/model.csv" > /dev/null || fail "generate --no-ik"
col=$(head -1 "$tmp/model.csv" | tr ',' '\n' | grep -n '^lfemur.RX$' | cut -d: -f1)
awk -F, -v c="$col" 'NR > 2 { s = NR - 2; d = $c - prev; if (d < 0) d = -d
        if (s >= 50 && s < 100) a += d; if (s >= 150 && s < 200) b += d; if (s >= 250 && s < 300) e += d }
    { prev = $c }
    END { printf "femur speed: stroll %.2f, dash %.2f, stroll %.2f deg/step\n", a / 50, b / 50, e / 50
          exit !(b > 1.3 * a && b > 1.3 * e) }' "$tmp/model.csv" || fail "the model does not switch between stroll and dash on command"
if "$tdbn" generate --model "$tmp/m.tdbn" --commands "walk@0" --out "$tmp/x.bvh" 2> "$tmp/err.txt"; then fail "walk accepted by a stroll/dash model"; fi
grep -q "unknown gait 'walk' (this model knows stroll and dash)" "$tmp/err.txt" || fail "message: $(cat "$tmp/err.txt")"

# The experiment on that data: no held-out clips, nothing named after subject 35, the command it ran.
"$tdbn" experiment --config "$fixtures/quick.json" $data --seeds 2 --stability-steps 600 --no-root-motion --out "$tmp/r" \
    > "$tmp/exp.txt" 2>&1 || { cat "$tmp/exp.txt"; fail "experiment on the described data"; }
r="$tmp/r/report.md"
grep -q "stroll-dash-stroll" "$r" || fail "the report does not name the test by its gaits"
grep -q "None: the data description names no held-out clips" "$r" || fail "held-out section does not say none"
grep -q "the data is not the paper's" "$r" || fail "the report does not say the data is not the paper's"
grep -q "paper original" "$r" && fail "the paper's columns are shown for other data"
grep -q "35_\|subject 35\|configs/paper.json values" "$r" && fail "the report names subject 35: $(grep -n '35_\|subject 35' "$r" | head -3)"
grep -q -- "--gait stroll=stroll_a.amc,stroll_b.amc,stroll_c.amc --gait dash=" "$r" || fail "the report does not print the command it ran"
grep -q '"seed_clip": "stroll_b.amc"' "$tmp/r/config.json" || fail "config.json does not hold the seed clip"
[ "$(wc -l < "$tmp/r/runs.csv")" -eq 9 ] || fail "runs.csv should have a header and 8 runs"

# A configuration that changes only the data files (the older two-gait form) trains: the seed
# clip comes from its own data, not subject 35's.
printf '{"data": {"skeleton": "body.asf", "walk": ["stroll_a.amc"], "run": ["dash_a.amc"]}, "layer1": {"epochs": 2}, "layer2": {"epochs": 1}}' > "$tmp/only_files.json"
"$tdbn" train --config "$tmp/only_files.json" --data "$d" --out "$tmp/f.tdbn" --quiet > /dev/null 2> "$tmp/err.txt" || fail "config with only data files: $(cat "$tmp/err.txt")"
# A missing seed clip is named with its key and option.
if "$tdbn" train $base --seed-clip nope.amc --out "$tmp/n.tdbn" 2> "$tmp/err.txt"; then fail "missing seed clip accepted"; fi
grep -q "nope.amc: cannot open.*config data.seed_clip, option --seed-clip" "$tmp/err.txt" || fail "seed clip message: $(cat "$tmp/err.txt")"
if "$tdbn" train $data --gait stroll=dash_a.amc --out "$tmp/n.tdbn" 2> "$tmp/err.txt"; then fail "a gait given twice accepted"; fi
grep -q "gait 'stroll' is given twice" "$tmp/err.txt" || fail "twice message: $(cat "$tmp/err.txt")"
if "$tdbn" train --data "$d" --skeleton body.asf --gait stroll=stroll_a.amc --out "$tmp/n.tdbn" 2> "$tmp/err.txt"; then fail "one gait accepted"; fi
grep -q "at least two gaits" "$tmp/err.txt" || fail "one-gait message: $(cat "$tmp/err.txt")"
if "$tdbn" train $data --held-out jog=stroll_c.amc --out "$tmp/n.tdbn" 2> "$tmp/err.txt"; then fail "held-out for an unknown gait accepted"; fi
grep -q -- "--held-out jog=stroll_c.amc: no gait 'jog' (the gaits are stroll and dash)" "$tmp/err.txt" || fail "held-out message: $(cat "$tmp/err.txt")"
[ ! -e "$tmp/n.tdbn" ] || fail "a refused training wrote a model"

# Another subject's motion on this skeleton trains, with a warning naming the bones.
if [ -f "$cmu/16/16_15.amc" ]; then
    cp "$cmu/16/16_15.amc" "$d/other.amc"
    "$tdbn" train --config "$fixtures/quick.json" --data "$d" --skeleton body.asf --gait stroll=other.amc,stroll_a.amc --gait dash=dash_a.amc \
        --out "$tmp/o.tdbn" --quiet > /dev/null 2> "$tmp/err.txt" || fail "training with another subject's clip: $(cat "$tmp/err.txt")"
    grep -q "other.amc: warning: the motion does not fit skeleton.*feet sink .* cm below the floor; the bones .*femur, .*tibia" "$tmp/err.txt" \
        || fail "no warning for another subject's motion: $(cat "$tmp/err.txt")"
    grep -q "stroll_a.amc: warning" "$tmp/err.txt" && fail "a clip of this subject was warned about"
fi
echo "data_description: all checks passed"
