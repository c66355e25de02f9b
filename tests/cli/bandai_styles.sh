#!/bin/sh
# Gaits and styles from the command line alone, by file name: the Bandai Namco dataset-2 walk and
# run in the normal and exhausted styles, labelled by --labels (the first nine clips of each
# cell trained on, the tenth held out by a label pattern). The model knows both axes; held-out
# clips are recognised as their gait on at least 95 % and their style on at least 70 % of the
# steps after the first 10 (the figures issue 24 asks of the data set); a script naming gait and
# style switches each axis on command; bad labels and unknown styles are refused, saying why.
set -u
tdbn="$1"; bandai="$2"
fail() { echo "FAIL: $*"; exit 1; }
d="$bandai/dataset-2"
if [ ! -f "$d/dataset-2_walk_normal_001.bvh" ]; then
    [ "${TDBN_REQUIRE_DATA:-0}" = 1 ] && fail "Bandai data not found in $bandai (TDBN_REQUIRE_DATA=1)"
    echo "Bandai data not found; skipped"; exit 0
fi
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT

"$tdbn" train --data "$d" --labels 'dataset-2_{gait}_{style}_00*.bvh' --gait walk --gait run \
    --style normal --style exhausted --held-out 'dataset-2_{gait}_{style}_010.bvh' \
    --out "$tmp/m.tdbn" --quiet > "$tmp/train.txt" 2>&1 \
    || { cat "$tmp/train.txt"; fail "train by labels"; }
grep -q "gaits walk and run, styles normal and exhausted, 36 clips" "$tmp/train.txt" \
    || fail "train does not name the gaits, the styles and 36 clips: $(cat "$tmp/train.txt")"

# share CSV COLUMN NAME: the share of the steps after the first 10 whose COLUMN is NAME.
share() {
    awk -F, -v col="$2" -v want="$3" 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == col) c = i; next }
        NR > 11 { n++; if ($c == want) k++ } END { printf "%d", n ? 100 * k / n : 0 }' "$1"
}
for gait in walk run; do
    for style in normal exhausted; do
        clip="${gait}_${style}_010"
        "$tdbn" analyze --model "$tmp/m.tdbn" --bvh "$d/dataset-2_$clip.bvh" --csv "$tmp/$clip.csv" \
            > "$tmp/$clip.txt" 2>&1 || { cat "$tmp/$clip.txt"; fail "analyze $clip"; }
        g=$(share "$tmp/$clip.csv" gait "$gait"); s=$(share "$tmp/$clip.csv" style "$style")
        echo "$clip: gait recognised on $g %, style on $s % of the steps after the first 10"
        [ "$g" -ge 95 ] || fail "$clip recognised as $gait on $g % of its steps"
        [ "$s" -ge 70 ] || fail "$clip recognised as $style on $s % of its steps"
    done
done

# On command, each axis switches: walk normal, walk exhausted, run exhausted.
"$tdbn" generate --model "$tmp/m.tdbn" --commands walk+normal@0,walk+exhausted@150,run+exhausted@300 \
    --steps 450 --out "$tmp/g.bvh" > /dev/null || fail "generate by gait and style"
"$tdbn" analyze --model "$tmp/m.tdbn" --bvh "$tmp/g.bvh" > "$tmp/g.txt" 2>&1 \
    || { cat "$tmp/g.txt"; fail "analyze the generated BVH"; }
grep -q "switches: step [0-9]* ([0-9.]* s) walk -> run;$" "$tmp/g.txt" \
    || fail "the gait does not switch once, walk -> run: $(cat "$tmp/g.txt")"
grep -q "style switches: step [0-9]* ([0-9.]* s) normal -> exhausted;$" "$tmp/g.txt" \
    || fail "the style does not switch once, normal -> exhausted: $(cat "$tmp/g.txt")"

# Refused, naming what was wrong.
refused() {
    want="$1"; shift
    if "$@" > "$tmp/err.txt" 2>&1; then fail "accepted: $*"; fi
    grep -qF -- "$want" "$tmp/err.txt" || fail "message for '$*' lacks '$want': $(cat "$tmp/err.txt")"
}
refused "label pattern 'nothing_{gait}_*.bvh' matches no file" \
    "$tdbn" train --data "$d" --labels 'nothing_{gait}_*.bvh' --out "$tmp/x.tdbn"
refused "must hold {gait} once" \
    "$tdbn" train --data "$d" --labels 'dataset-2_{style}_*.bvh' --out "$tmp/x.tdbn"
refused "for the gaits walk and run and the styles tired" \
    "$tdbn" train --data "$d" --labels 'dataset-2_{gait}_{style}_00*.bvh' --gait walk --gait run \
    --style tired --style sleepy --out "$tmp/x.tdbn"
refused "config.data.styles (option --style): a clip's style comes from its name" \
    "$tdbn" train --data "$d" --gait walk='dataset-2_walk_normal_00*.bvh' \
    --gait run='dataset-2_run_normal_00*.bvh' --style normal --style exhausted --out "$tmp/x.tdbn"
refused "unknown gait or style 'tired'" \
    "$tdbn" generate --model "$tmp/m.tdbn" --commands walk+tired@0 --out "$tmp/x.bvh"
refused "--turn: this model has no learned turn" \
    "$tdbn" generate --model "$tmp/m.tdbn" --turn 30@0 --out "$tmp/x.bvh"
[ -e "$tmp/x.tdbn" ] || [ -e "$tmp/x.bvh" ] && fail "a refused command wrote its output"

# A model with a learned turn reads a clip's own turn as its input: analyze says the range and
# writes it per step; the turn-left clip turns left (a positive heading rate) by 40 deg/s or more.
styles="$(dirname "$0")/../../assets/models/bandai_styles.tdbn"
"$tdbn" analyze --model "$styles" --bvh "$d/dataset-2_walk-turn-left_normal_034.bvh" \
    --csv "$tmp/turn.csv" > "$tmp/turn.txt" 2>&1 || { cat "$tmp/turn.txt"; fail "analyze a turn"; }
grep -q "turn (the model's turn input, read from the clip)" "$tmp/turn.txt" \
    || fail "analyze does not give the clip's turn: $(cat "$tmp/turn.txt")"
most=$(awk -F, 'NR == 1 { for (i = 1; i <= NF; i++) if ($i == "turn_rate_deg_s") c = i; next }
    c && $c > m { m = $c } END { printf "%d", m }' "$tmp/turn.csv")
[ "$most" -ge 40 ] || fail "the turn-left clip's turn read as at most $most deg/s"
echo "bandai_styles: passed"
