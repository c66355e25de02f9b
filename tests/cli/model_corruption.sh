#!/bin/sh
# Corrupted model files (tests/support/model_corruptions.h: truncations at a stride, seeded bit
# flips, metadata, header and tensor edits with the checksum recomputed) through
# `tdbn generate` and `tdbn-viewer --headless`: each refused with exit status 1 (no signal),
# within 10 s and (outside the sanitizer build) 1 GB of address space, with a message naming the
# file and the reason, and no output file.
# Arguments: TDBN VIEWER-or-"" CORRUPT_MODELS MODEL SANITIZED(0|1)
set -u
tdbn="$1"; viewer="$2"; corrupt="$3"; model="$4"; sanitized="$5"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset DISPLAY
mkdir "$tmp/models" "$tmp/out"
"$corrupt" "$model" "$tmp/models" 61007 8 || fail "corrupt_models"
tab=$(printf '\t')

# check WHAT NAME REASON COMMAND...: exit status 1, the file and the reason in stderr, no output.
check() {
    what="$1"; name="$2"; reason="$3"; shift 3
    (if [ "$sanitized" != 1 ]; then ulimit -v 1048576; fi; exec timeout -s KILL 10 "$@") > /dev/null 2> "$tmp/err"
    code=$?
    [ "$code" -eq 1 ] || fail "$what on $name: exit status $code (want 1): $(cat "$tmp/err")"
    grep -qF "$name.tdbn" "$tmp/err" || fail "$what on $name: the message does not name the file: $(cat "$tmp/err")"
    grep -qF -- "$reason" "$tmp/err" || fail "$what on $name: the message lacks '$reason': $(cat "$tmp/err")"
    [ -z "$(ls -A "$tmp/out")" ] || fail "$what on $name left $(ls -A "$tmp/out")"
}

generated=0; viewed=0; k=0; seen=" "
while IFS="$tab" read -r name stage field reason; do
    file="$tmp/models/$name.tdbn"
    check generate "$name" "$reason" "$tdbn" generate --model "$file" --steps 20 --out "$tmp/out/x.bvh" --csv "$tmp/out/x.csv"
    generated=$((generated + 1))
    # The viewer (which shows the motion, never its BVH form) on one edit of every field and on
    # every fourth cut or flip: a viewer start costs a few tenths of a second.
    k=$((k + 1))
    case "$field" in
        cut|flip) [ $((k % 4)) -eq 0 ] || continue ;;
        *) case "$seen" in *" $field "*) continue ;; esac; seen="$seen$field " ;;
    esac
    if [ -n "$viewer" ] && [ "$stage" != bvh ]; then
        check viewer "$name" "$reason" "$viewer" --headless --frames 2 --size 64x64 --no-video --model "$file" --out "$tmp/out/f"
        viewed=$((viewed + 1))
    fi
done < "$tmp/models/expected.tsv"
[ "$generated" -gt 50 ] || fail "only $generated corrupted models"
[ -z "$viewer" ] || [ "$viewed" -gt 20 ] || fail "only $viewed corrupted models through the viewer"
# The untouched model still works through both.
"$tdbn" generate --model "$model" --steps 20 --out "$tmp/x.bvh" > /dev/null || fail "generate on the untouched model"
if [ -n "$viewer" ]; then
    "$viewer" --headless --frames 2 --size 64x64 --no-video --model "$model" --out "$tmp/f" > /dev/null 2>&1 || fail "viewer on the untouched model"
fi
echo "model_corruption: $generated models refused by tdbn generate, $viewed by tdbn-viewer"
