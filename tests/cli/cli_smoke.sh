#!/bin/sh
# The tdbn command line on real data and on bad input: exit codes, messages and the numbers written.
set -u
# Arguments: tdbn, the fixtures folder, the build's CMU folder (TDBN_CMU_DIR in the environment
# replaces it), check_generated_files. TDBN_REQUIRE_DATA=1: missing data fails instead of skipping.
tdbn="$1"; fixtures="$2"; cmu="${TDBN_CMU_DIR:-$3}"; check_generated="$4"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }

"$tdbn" info "$fixtures/tiny.asf" "$fixtures/tiny.amc" > "$tmp/info.txt" || fail "info on fixtures"
grep -q "3 frames at 120 fps" "$tmp/info.txt" || fail "info frame count"
"$tdbn" info --json "$fixtures/tiny.asf" "$fixtures/tiny.amc" | grep -q '"frames": 3' || fail "info --json"

# Bad input: non-zero exit and a message naming file and line.
printf ':units\n  length zero\n' > "$tmp/bad.asf"
if "$tdbn" info "$tmp/bad.asf" 2> "$tmp/err.txt"; then fail "bad ASF accepted"; fi
grep -q "bad.asf:2: expected a number for length unit" "$tmp/err.txt" || fail "bad ASF message: $(cat "$tmp/err.txt")"
if "$tdbn" info /nonexistent.asf 2>/dev/null; then fail "missing file accepted"; fi

# Conversion refuses to overwrite without --force and leaves the existing file intact.
"$tdbn" convert --asf "$fixtures/tiny.asf" --amc "$fixtures/tiny.amc" --out "$tmp/t.bvh" > /dev/null || fail "convert"
cp "$tmp/t.bvh" "$tmp/t0.bvh"
if "$tdbn" convert --asf "$fixtures/tiny.asf" --amc "$fixtures/tiny.amc" --out "$tmp/t.bvh" 2>/dev/null; then fail "overwrote without --force"; fi
cmp -s "$tmp/t.bvh" "$tmp/t0.bvh" || fail "existing output changed"
"$tdbn" convert --asf "$fixtures/tiny.asf" --bvh "$tmp/t.bvh" --out "$tmp/t.amc" > /dev/null || fail "convert back"
"$tdbn" info "$fixtures/tiny.asf" "$tmp/t.amc" | grep -q "3 frames" || fail "converted AMC unreadable"

# Generation from the bundled model, and its bad input.
model="$fixtures/../../assets/models/original.tdbn"
"$tdbn" generate --model "$model" --steps 120 --commands "walk@0,run@60" --travel none --no-ik --out "$tmp/g.bvh" --amc "$tmp/g.amc" --csv "$tmp/g.csv" > /dev/null || fail "generate"
grep -q "Frames: 120" "$tmp/g.bvh" || fail "generated BVH frame count"
grep -q "Frame Time: 0.025" "$tmp/g.bvh" || fail "generated BVH is not at 40 Hz"
# The numbers in the three files are the motion the engine generates from the model and script
# (no travel, no IK: the generator's own frames).
"$check_generated" "$model" "walk@0,run@60" 120 "$tmp/g.bvh" "$tmp/g.amc" "$tmp/g.csv" || fail "generated files do not hold the generated motion"
# By default both kinds travel: the root-motion model by its channels, the in-place one by its
# planted feet; root TZ (CSV column 7) moves forward by metres (centimetre units), and says so.
"$tdbn" generate --model "$fixtures/../../assets/models/original_root_motion.tdbn" --steps 120 --csv "$tmp/rm.csv" > "$tmp/rm.txt" || fail "generate with root motion"
grep -q "travel model, feet planted: [0-9.]* m/s" "$tmp/rm.txt" || fail "generate does not report the root-motion travel: $(cat "$tmp/rm.txt")"
awk -F, 'NR == 2 { z0 = $7 } END { d = $7 - z0; if (d < 0) d = -d; exit !(d > 20) }' "$tmp/rm.csv" || fail "root-motion model does not travel"
"$tdbn" generate --model "$model" --steps 120 --csv "$tmp/feet.csv" > "$tmp/feet.txt" || fail "generate with feet travel"
grep -q "travel feet, feet planted: [0-9.]* m/s" "$tmp/feet.txt" || fail "generate does not report the feet's travel: $(cat "$tmp/feet.txt")"
awk -F, 'NR == 2 { z0 = $7 } END { d = $7 - z0; if (d < 0) d = -d; exit !(d > 20) }' "$tmp/feet.csv" || fail "in-place model does not travel by its feet"
awk -F, 'NR == 2 { z0 = $7 } END { d = $7 - z0; if (d < 0) d = -d; exit !(d < 1) }' "$tmp/g.csv" || fail "--travel none travels"
# A heading script turns the travel direction (a quarter turn: TX grows, TZ stops growing).
"$tdbn" generate --model "$model" --steps 400 --heading "0@0,90@150" --csv "$tmp/turn.csv" > /dev/null || fail "generate with a heading script"
awk -F, 'NR == 352 { x0 = $5; z0 = $7 } NR == 401 { dx = $5 - x0; dz = $7 - z0; if (dx < 0) dx = -dx; if (dz < 0) dz = -dz; exit !(dx > 20 && dz < dx / 5) }' "$tmp/turn.csv" || fail "the heading script does not turn the travel"
head -1 "$tmp/g.csv" | grep -q "^step,time_s,command.walk,command.run,root.TX,root.TY,root.TZ" || fail "CSV header"
check_error() {  # expected-substring, then the command
    want="$1"; shift
    if "$@" > /dev/null 2> "$tmp/err.txt"; then fail "accepted: $*"; fi
    grep -q -- "$want" "$tmp/err.txt" || fail "message for '$*' lacks '$want': $(cat "$tmp/err.txt")"
}
check_error "is not after step 100" "$tdbn" generate --model "$model" --commands "walk@0,run@100,walk@50" --out "$tmp/x.bvh"
check_error "unknown gait 'jog' (this model knows walk and run)" "$tdbn" generate --model "$model" --commands "walk@0,jog@10" --out "$tmp/x.bvh"
check_error "already exists" "$tdbn" generate --model "$model" --out "$tmp/g.bvh"
check_error "converts to BVH; name the output .bvh" "$tdbn" convert --asf "$fixtures/tiny.asf" --amc "$fixtures/tiny.amc" --out "$tmp/x.amc"
check_error "--travel: unknown mode 'fly'" "$tdbn" generate --model "$model" --travel fly --out "$tmp/x.bvh"
check_error "--heading" "$tdbn" generate --model "$model" --heading "90@x" --out "$tmp/x.bvh"
check_error "/nonexistent/dir/x.bvh" "$tdbn" generate --model "$model" --out /nonexistent/dir/x.bvh
check_error "cannot open" "$tdbn" generate --model "$tmp/none.tdbn" --out "$tmp/x.bvh"
head -c 1000 "$model" > "$tmp/cut.tdbn"
check_error "cut.tdbn" "$tdbn" generate --model "$tmp/cut.tdbn" --out "$tmp/x.bvh"
[ ! -e "$tmp/x.bvh" ] || fail "a failed run left an output file"
ls "$tmp" | grep -q "tmp-" && fail "a temporary file was left behind"

if [ -f "$cmu/35/35.asf" ]; then
    "$tdbn" info "$cmu/35/35.asf" "$cmu/35/35_01.amc" > "$tmp/35.txt" || fail "info on 35_01"
    grep -q "358 frames at 120 fps" "$tmp/35.txt" || fail "35_01 frames"
    grep -q "left_ankle  *lfoot" "$tmp/35.txt" || fail "info shows the rig's roles"
    "$tdbn" convert --asf "$cmu/35/35.asf" --amc "$cmu/35/35_01.amc" --fps 30 --out "$tmp/35_01.bvh" > /dev/null || fail "convert 35_01"
    grep -q "Frames: 90" "$tmp/35_01.bvh" || fail "resampled frame count"
    # Training refuses a skeleton that does not match the motions, naming the file.
    mkdir "$tmp/mismatch" && cp "$fixtures/tiny.asf" "$tmp/mismatch/35.asf" && ln -s "$cmu"/35/*.amc "$tmp/mismatch/"
    check_error "35_01.amc:.*does the skeleton match the motions" "$tdbn" train --data "$tmp/mismatch" --out "$tmp/m.tdbn"
    printf '{"layer1": {"epochz": 3}}' > "$tmp/bad.json"
    check_error "unknown key config.layer1.epochz" "$tdbn" train --config "$tmp/bad.json" --data "$cmu/35" --out "$tmp/m.tdbn"
    [ ! -e "$tmp/m.tdbn" ] || fail "a failed training left a model"
elif [ "${TDBN_REQUIRE_DATA:-0}" = 1 ]; then
    fail "$cmu/35/35.asf not found and TDBN_REQUIRE_DATA=1: the data checks cannot skip"
else
    echo "cli_smoke: $cmu/35/35.asf not found; the data checks skipped (TDBN_REQUIRE_DATA=1 makes this a failure)"
fi
echo "cli_smoke: all checks passed"
