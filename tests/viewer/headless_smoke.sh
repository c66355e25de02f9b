#!/bin/sh
# tdbn-viewer --headless with no display: PNG frames (and an MP4 when ffmpeg is installed), the
# contact sheet, and clear errors for bad input with nothing half-written.
set -u
viewer="$1"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
unset DISPLAY
"$viewer" --headless --ui --frames 20 --commands "walk@0,run@10" --size 160x120 --out "$out/f" > "$out/log" 2>&1 \
    || { cat "$out/log"; fail "headless run exited non-zero"; }
[ "$(ls "$out/f" | grep -c '^frame_000[01][0-9]\.png$')" -eq 20 ] || fail "expected frame_00000.png .. frame_00019.png"
ls "$out/f" | grep -q '\.tmp' && fail "temporary files left behind"
head -c 24 "$out/f/frame_00019.png" | od -An -tx1 | tr -d ' \n' | grep -q "^89504e470d0a1a0a0000000d49484452000000a000000078" \
    || fail "frame_00019.png is not a 160x120 PNG"
if command -v ffprobe > /dev/null; then
    [ "$(ffprobe -v error -count_frames -show_entries stream=nb_read_frames -of csv=p=0 "$out/f/frames.mp4")" = 20 ] \
        || fail "frames.mp4 should hold 20 frames"
fi
# The same frames on every run: a frame is a model step, and so is its clock (the command's blend,
# the camera's follow), whatever the frame took to render.
for run in 1 2; do
    "$viewer" --headless --frames 30 --commands "walk@0,run@5" --size 160x120 --out "$out/same$run" \
        > "$out/log" 2>&1 || { cat "$out/log"; fail "headless run $run exited non-zero"; }
done
for f in "$out/same1"/frame_*.png; do
    cmp -s "$f" "$out/same2/$(basename "$f")" || fail "$(basename "$f") differs between two runs"
done
"$viewer" --contact-sheet "$out/sheet.png" > "$out/log" 2>&1 || { cat "$out/log"; fail "contact sheet failed"; }
[ -s "$out/sheet.png" ] || fail "no contact sheet"
# Bad input: a missing model, an unwritable folder.
if "$viewer" --headless --frames 2 --model /nonexistent/m.tdbn --out "$out/g" 2> "$out/err"; then fail "missing model accepted"; fi
grep -q "/nonexistent/m.tdbn" "$out/err" || fail "the error does not name the model file"
if "$viewer" --headless --frames 2 --out /proc/tdbn-cannot-write 2> "$out/err"; then fail "unwritable output accepted"; fi
grep -q "/proc/tdbn-cannot-write" "$out/err" || fail "the error does not name the output folder"
echo "headless_smoke: all checks passed"
