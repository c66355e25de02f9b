#!/bin/sh
# BVH on another rig, from the command line alone: the Bandai Namco dataset-2 walk and run of
# the normal style (clips by glob, the last two of each gait held out, configs/bandai.json).
# The model trains, recognises the held-out clips (at least 95 % of the steps after the first
# 10), switches walk -> run -> walk on command, writes BVH on the data's own hierarchy and channel
# order, refuses AMC output and a clip of another rig, and the viewer-free tools describe it.
set -u
tdbn="$1"; configs="$2"; bandai="$3"
fail() { echo "FAIL: $*"; exit 1; }
d="$bandai/dataset-2"
if [ ! -f "$d/dataset-2_walk_normal_001.bvh" ]; then
    [ "${TDBN_REQUIRE_DATA:-0}" = 1 ] && fail "Bandai data not found in $bandai (TDBN_REQUIRE_DATA=1)"
    echo "Bandai data not found; skipped"; exit 0
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$tdbn" info "$d/dataset-2_walk_normal_001.bvh" > "$tmp/info.txt" || fail "info on a Bandai file"
grep -q "left_ankle *Foot_L" "$tmp/info.txt" || fail "info does not show the rig's roles"

"$tdbn" train --config "$configs/bandai.json" --data "$d" --out "$tmp/m.tdbn" --quiet \
    > "$tmp/train.txt" 2>&1 || { cat "$tmp/train.txt"; fail "train on the Bandai clips"; }
if grep -q "stands still" "$tmp/train.txt"; then fail "the model stands still: $(cat "$tmp/train.txt")"; fi

# Held-out clips: recognised as their gait on at least 95 % of the steps after the first 10.
for clip in walk_normal_023 walk_normal_024 run_normal_051 run_normal_052; do
    gait=${clip%%_*}
    "$tdbn" analyze --model "$tmp/m.tdbn" --bvh "$d/dataset-2_$clip.bvh" --csv "$tmp/$clip.csv" \
        > "$tmp/$clip.txt" 2>&1 || { cat "$tmp/$clip.txt"; fail "analyze $clip"; }
    share=$(awk -F, -v g="$gait" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "gait") c = i; next }
        NR > 11 { n++; if ($c == g) k++ } END { printf "%d", n ? 100 * k / n : 0 }' "$tmp/$clip.csv")
    [ "$share" -ge 95 ] || fail "$clip recognised as $gait on $share % of its steps after the first 10"
    echo "$clip: $share % of steps recognised as $gait"
done

# Walk, run, walk: the generated motion is recognised as what was commanded, switching each way.
"$tdbn" generate --model "$tmp/m.tdbn" --commands walk@0,run@100,walk@200 --out "$tmp/g.bvh" \
    > /dev/null || fail "generate"
"$tdbn" analyze --model "$tmp/m.tdbn" --bvh "$tmp/g.bvh" > "$tmp/g.txt" 2>&1 \
    || { cat "$tmp/g.txt"; fail "analyze the generated BVH (does it read back on its rig?)"; }
grep -q "walk -> run" "$tmp/g.txt" && grep -q "run -> walk" "$tmp/g.txt" \
    || fail "the generated walk-run-walk does not switch each way: $(cat "$tmp/g.txt")"

# The BVH written has the data's hierarchy and channel order.
sed -n '/^MOTION/q;p' "$d/dataset-2_walk_normal_001.bvh" | grep -E "ROOT|JOINT|CHANNELS" \
    | tr -s ' \t' ' ' | sed 's/ *$//' > "$tmp/h_in.txt"
sed -n '/^MOTION/q;p' "$tmp/g.bvh" | grep -E "ROOT|JOINT|CHANNELS" | tr -s ' \t' ' ' \
    | sed 's/ *$//' > "$tmp/h_out.txt"
cmp -s "$tmp/h_in.txt" "$tmp/h_out.txt" || fail "generated BVH hierarchy differs: $(diff "$tmp/h_in.txt" "$tmp/h_out.txt" | head -5)"

# AMC output needs an ASF skeleton; a clip of another rig is refused, saying so.
if "$tdbn" generate --model "$tmp/m.tdbn" --amc "$tmp/g.amc" > "$tmp/amc.txt" 2>&1; then
    fail "AMC output of a BVH model was accepted"
fi
grep -q "ASF" "$tmp/amc.txt" || fail "AMC refusal does not say why: $(cat "$tmp/amc.txt")"
[ -e "$tmp/g.amc" ] && fail "a refused AMC output was written"
cmu_bvh="$bandai/../cmu/16/16_15.bvh"
if [ -f "$cmu_bvh" ]; then
    if "$tdbn" analyze --model "$tmp/m.tdbn" --bvh "$cmu_bvh" > "$tmp/other.txt" 2>&1; then
        fail "a CMU clip was analysed by the Bandai model"
    fi
    grep -q "retargeting" "$tmp/other.txt" || fail "another rig's clip: $(cat "$tmp/other.txt")"
fi
echo "bandai_bvh: passed"
