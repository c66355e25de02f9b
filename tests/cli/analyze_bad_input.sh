#!/bin/sh
# `tdbn analyze`: its outputs on a clip, and bad input refused with a clear message, exit status 1
# and nothing written: a clip of another channel layout, a clip missing channels the model needs,
# a clip shorter than the model's history, an empty clip, a file that is not a gait model.
set -u
tdbn="$1"; fixtures="$2"; cmu="$3"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
model="$fixtures/../../assets/models/original.tdbn"
csv="$tmp/out.csv"

check_error() {  # expected-substring, then the command; also checks that no CSV was written
    want="$1"; shift
    if "$@" --csv "$csv" > /dev/null 2> "$tmp/err.txt"; then fail "accepted: $*"; fi
    grep -q -- "$want" "$tmp/err.txt" || fail "message for '$*' lacks '$want': $(cat "$tmp/err.txt")"
    [ ! -e "$csv" ] || fail "a failed run wrote $csv: $*"
}

# Clips on the model's own skeleton, made by the model: 200 steps of walk then run, written as AMC
# at the model's step rate (40 Hz), and one of 3 steps.
"$tdbn" generate --model "$model" --steps 200 --commands "walk@0,run@100" --amc "$tmp/g.amc" > /dev/null || fail "generate"
"$tdbn" generate --model "$model" --steps 3 --amc "$tmp/short.amc" > /dev/null || fail "generate short"
"$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --fps 40 --csv "$csv" > "$tmp/out.txt" || fail "analyze"
grep -q "200 model steps at 40 Hz" "$tmp/out.txt" || fail "step count: $(cat "$tmp/out.txt")"
grep -q "switches: step [0-9]* ([0-9.]* s) walk -> run" "$tmp/out.txt" || fail "no walk -> run switch: $(cat "$tmp/out.txt")"
head -1 "$csv" | grep -qx "step,time_s,posterior.walk,posterior.run,gait,prediction_error" || fail "CSV header: $(head -1 "$csv")"
[ "$(wc -l < "$csv")" -eq 201 ] || fail "CSV rows: $(wc -l < "$csv")"
awk -F, 'NR == 101 { exit !($5 == "walk") }' "$csv" || fail "step 99 not walk"
awk -F, 'END { exit !($5 == "run" && $4 > 0.9) }' "$csv" || fail "last step not run"
"$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --fps 40 --json | grep -q '"latency_steps": 0' || fail "--json"
cp "$csv" "$tmp/kept.csv"
if "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --csv "$csv" 2> "$tmp/err.txt"; then fail "overwrote the CSV without --force"; fi
grep -q "out.csv: already exists (use --force to overwrite)" "$tmp/err.txt" || fail "existing CSV message: $(cat "$tmp/err.txt")"
rm "$csv"

# Bad input.
check_error "short.amc: the clip is too short: 3 frames at 120 fps, and the model needs 10" "$tdbn" analyze --model "$model" --amc "$tmp/short.amc"
printf ':FULLY-SPECIFIED\n:DEGREES\n' > "$tmp/empty.amc"
check_error "empty.amc:2: no frames" "$tdbn" analyze --model "$model" --amc "$tmp/empty.amc"
check_error "tiny.amc:6: unknown bone 'thigh'" "$tdbn" analyze --model "$model" --amc "$fixtures/tiny.amc"
check_error "tiny.amc: the clip lacks 50 channels the model needs: lfemur.RX" "$tdbn" analyze --model "$model" --asf "$fixtures/tiny.asf" --amc "$fixtures/tiny.amc"
check_error "tiny.bvh: cannot read its motion as skeleton 'VICON' channels: BVH has no joint 'root'" "$tdbn" analyze --model "$model" --bvh "$fixtures/tiny.bvh"
check_error "tiny.asf: not a .tdbn model" "$tdbn" analyze --model "$fixtures/tiny.asf" --amc "$tmp/g.amc"
check_error "nothing to analyse" "$tdbn" analyze --model "$model"
# A clip on another rig (Bandai Namco's names) is refused as such, not read joint by joint.
bandai="$cmu/../bandai/dataset-2/dataset-2_walk_normal_001.bvh"
if [ -f "$bandai" ]; then
    check_error "the clip is on another rig than skeleton 'VICON' (its left_hip is UpperLeg_L, the skeleton's lfemur)" "$tdbn" analyze --model "$model" --bvh "$bandai"
fi
check_error "--rollout: the rollout length must be 1 to 1000 steps" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --rollout 0
check_error "--switch-probability: must be in \[0, 1)" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --switch-probability 1
check_error "none.amc" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" "$tmp/none.amc"
if command -v python3 > /dev/null; then
    # A valid model container whose kind is not a gait model (checksum recomputed).
    python3 - "$model" "$tmp/other.tdbn" <<'EOF'
import struct, sys
b = bytearray(open(sys.argv[1], 'rb').read())
i = b.find(b'"kind":"tdbn-gait"')
b[i:i + 18] = b'"kind":"tdbn-xxxx"'
h = 0xcbf29ce484222325
for x in b[:-8]:
    h = ((h ^ x) * 0x100000001b3) & 0xffffffffffffffff
b[-8:] = struct.pack('<Q', h)
open(sys.argv[2], 'wb').write(b)
EOF
    check_error "other.tdbn: not a gait model" "$tdbn" analyze --model "$tmp/other.tdbn" --amc "$tmp/g.amc"
fi
# An existing CSV survives a failed run with --force.
cp "$tmp/kept.csv" "$csv"
if "$tdbn" analyze --model "$model" --amc "$tmp/short.amc" --csv "$csv" --force 2> /dev/null; then fail "short clip accepted"; fi
cmp -s "$csv" "$tmp/kept.csv" || fail "a failed run changed the existing CSV"
rm "$csv"
ls "$tmp" | grep -q "tmp-" && fail "a temporary file was left behind"

if [ -f "$cmu/16/16.asf" ]; then
    # Another subject: analysed through the model's channels, with a warning; the BVH of the same take too.
    "$tdbn" analyze --model "$model" --asf "$cmu/16/16.asf" --amc "$cmu/16/16_15.amc" --bvh "$cmu/16/16_15.bvh" > "$tmp/16.txt" 2> "$tmp/16.err" || fail "16_15"
    grep -q "16_15.amc: warning: the clip's skeleton differs from the model's" "$tmp/16.err" || fail "no skeleton warning: $(cat "$tmp/16.err")"
    [ "$(grep -c "recognised (steps 3-156): walk 9[0-9]" "$tmp/16.txt")" -eq 2 ] || fail "16_15 not walk: $(cat "$tmp/16.txt")"
    check_error "16_15.bvh: cannot read its motion as skeleton 'VICON' channels: skeletons do not match" "$tdbn" analyze --model "$model" --bvh "$cmu/16/16_15.bvh"
fi
echo "analyze: outputs and bad input OK"
