#!/bin/sh
# The tdbn command line on real data (when present) and on bad input: exit codes and messages.
set -u
tdbn="$1"; fixtures="$2"; cmu="$3"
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

if [ -f "$cmu/35/35.asf" ]; then
    "$tdbn" info "$cmu/35/35.asf" "$cmu/35/35_01.amc" > "$tmp/35.txt" || fail "info on 35_01"
    grep -q "358 frames at 120 fps" "$tmp/35.txt" || fail "35_01 frames"
    "$tdbn" convert --asf "$cmu/35/35.asf" --amc "$cmu/35/35_01.amc" --fps 30 --out "$tmp/35_01.bvh" > /dev/null || fail "convert 35_01"
    grep -q "Frames: 90" "$tmp/35_01.bvh" || fail "resampled frame count"
fi
echo "cli_smoke: all checks passed"
