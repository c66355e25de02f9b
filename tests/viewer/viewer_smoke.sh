#!/bin/sh
# tdbn-viewer in a real window under Xvfb: a scripted walk-run-walk for 300 frames, then exit.
# Checks the exit code, that the frame log shows the commanded gait changes at steps 100 and 200,
# that the legs move in every phase, and that the screenshot is a PNG of the window's size.
set -u
viewer="$1"
out=$(mktemp -d); trap 'rm -rf "$out"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
command -v xvfb-run > /dev/null || fail "xvfb-run is missing (scripts/setup.sh installs xvfb)"
xvfb-run -a -s "-screen 0 1280x720x24" "$viewer" --commands "walk@0,run@100,walk@200" --frames 300 --quit \
    --frame-log "$out/frames.csv" --screenshot "$out/shot.png" --side-by-side > "$out/stdout.txt" 2> "$out/stderr.txt" \
    || { cat "$out/stderr.txt"; fail "viewer exited non-zero"; }
[ "$(wc -l < "$out/frames.csv")" -eq 301 ] || fail "frame log should have 300 rows"
# Columns: frame,step,command,root.RY,lfoot.RX,rfoot.RX. Step s is taken with the command of step s - 1.
awk -F, 'NR > 1 {
    s = $2 - 1; want = (s >= 100 && s < 200) ? 1 : 0
    if ($3 != want) { print "step " s ": command " $3 ", expected " want; bad = 1 }
    phase = (s < 100) ? 0 : (s < 200 ? 1 : 2)
    if (!(phase in lo) || $5 < lo[phase]) lo[phase] = $5
    if (!(phase in hi) || $5 > hi[phase]) hi[phase] = $5
} END {
    for (p = 0; p < 3; ++p) if (hi[p] - lo[p] < 15) { print "phase " p ": lfoot RX range " hi[p] - lo[p] " degrees, the gait has stopped"; bad = 1 }
    exit bad
}' "$out/frames.csv" || fail "frame log does not show the commanded walk-run-walk"
head -c 24 "$out/shot.png" | od -An -tx1 | tr -d ' \n' | grep -q "^89504e470d0a1a0a0000000d4948445200000500000002d0" \
    || fail "screenshot is not a 1280x720 PNG"
echo "viewer_smoke: all checks passed"
