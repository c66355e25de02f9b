#!/bin/sh
# Hostile and unlucky input through tdbn and tdbn-viewer (issue 14): every case is refused with
# exit status 1, never a signal, with a message naming the option or file and the limit, within
# 10 s and (outside the sanitizer build, whose shadow memory needs a large address space) 1 GB
# of address space, and leaves no output or temporary file behind. Faults: outputs that appear
# together or not at all, temporaries of killed processes, fsync before rename, children that
# die with their parent.
# Arguments: TDBN VIEWER-or-"" FIXTURES CMU_DIR SANITIZED(0|1)
set -u
tdbn="$1"; viewer="$2"; fixtures="$3"; cmu="$4"; sanitized="$5"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
model="$fixtures/../../assets/models/original.tdbn"
asf="$fixtures/tiny.asf"; amc="$fixtures/tiny.amc"

# refused WANT COMMAND...: exit status 1 within the limits, WANT in stderr, nothing in $tmp/out.
refused() {
    want="$1"; shift
    rm -rf "$tmp/out"; mkdir "$tmp/out"
    (if [ "$sanitized" != 1 ]; then ulimit -v 1048576; fi; exec timeout -s KILL 10 "$@") > "$tmp/stdout" 2> "$tmp/err"
    code=$?
    [ "$code" -eq 1 ] || fail "exit status $code (want 1) for: $* : $(cat "$tmp/err")"
    grep -qF -- "$want" "$tmp/err" || fail "message for '$*' lacks '$want': $(cat "$tmp/err")"
    # The error is short (warnings about the data, e.g. a skeleton that does not fit, aside).
    errors=$(grep -v ': warning: ' "$tmp/err" | wc -c)
    [ "$errors" -lt 400 ] || fail "message for '$*' is $errors bytes long: $(cat "$tmp/err")"
    [ -z "$(ls -A "$tmp/out")" ] || fail "'$*' left $(ls -A "$tmp/out")"
}
# works COMMAND...: exit status 0 within the same limits.
works() {
    (if [ "$sanitized" != 1 ]; then ulimit -v 1048576; fi; exec timeout -s KILL 20 "$@") > "$tmp/stdout" 2> "$tmp/err" \
        || fail "failed: $* : $(cat "$tmp/err")"
}
out="$tmp/out"

# 1. Frame rates: bounded where they enter, and the frames a resampling would make.
for fps in 1e12:1e+12 1e308:1e+308 1e7:1e+07; do
    refused "--fps: ${fps#*:} is more than the limit of 10000" "$tdbn" convert --asf "$asf" --amc "$amc" --out "$out/x.bvh" --fps "${fps%:*}"
done
refused "--amc-fps: 0 is less than the minimum of 0.01" "$tdbn" convert --asf "$asf" --amc "$amc" --out "$out/x.bvh" --amc-fps 0
refused "--fps: 1e+07 is more than the limit of 10000" "$tdbn" info --fps 1e7 "$asf" "$amc"
awk '/^1$/ { body = 1 } body && /^2$/ { exit } body && !/^1$/ { frame = frame $0 "\n" } END {
        printf ":DEGREES\n"; for (f = 1; f <= 11; ++f) printf "%d\n%s", f, frame }' "$amc" > "$tmp/eleven.amc"
refused "would give 10000001 frames of 12 channels, more than the limit of 10000000 values" \
    "$tdbn" convert --asf "$asf" --amc "$tmp/eleven.amc" --amc-fps 0.01 --fps 10000 --out "$out/x.bvh"
# The same bound where `tdbn analyze` brings a clip to the model's rate: 20 frames said to be
# at 0.01 fps are 228,001 frames at the model's 120 fps.
"$tdbn" generate --model "$model" --steps 20 --amc "$tmp/g.amc" > /dev/null || fail "generate g.amc"
refused "g.amc: at the model's rate: resampling 20 frames at 0.01 fps to 120 fps would give 228001 frames of 62 channels, more than the limit of 10000000 values" \
    "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --fps 0.01 --csv "$out/a.csv"
refused "--fps: 'inf' is not a finite number" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --fps inf

# 2. A 9 KB BVH claiming 9,999,999 frames of 60 joints: bounded by what the file holds.
{
    printf 'HIERARCHY\nROOT j0\n{\n  OFFSET 0 0 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n'
    j=1; while [ $j -lt 60 ]; do printf 'JOINT j%d\n{\n  OFFSET 0 1 0\n  CHANNELS 6 Xposition Yposition Zposition Zrotation Xrotation Yrotation\n' $j; j=$((j + 1)); done
    printf 'End Site\n{\n  OFFSET 0 1 0\n}\n'
    j=0; while [ $j -lt 60 ]; do printf '}\n'; j=$((j + 1)); done
    printf 'MOTION\nFrames: 9999999\nFrame Time: 0.0083333\n'
    awk 'BEGIN { for (c = 0; c < 360; ++c) printf c ? " 0" : "0"; printf "\n" }'
} > "$tmp/huge.bvh"
line=$(grep -n '^Frames:' "$tmp/huge.bvh" | cut -d: -f1)
refused "huge.bvh:$line: Frames: 9999999 is more than the 720 bytes after it can hold" "$tdbn" info "$tmp/huge.bvh"
refused "Frames: 9999999 is more than" "$tdbn" convert --asf "$asf" --bvh "$tmp/huge.bvh" --out "$out/x.amc"

# 4 and 6. Values that overflow when converted: an ASF root at 1e308, an AMC in radians with a
# value of 1e308, a root translation of 1e308: beyond any motion (issue 27: 1e6 degrees or
# units), refused where they enter, naming the file, line and channel.
sed 's/position 0 0 0/position 1e308 0 0/' "$asf" > "$tmp/far.asf"
refused "far.asf:13: root position is beyond any length of motion" "$tdbn" info "$tmp/far.asf"
refused "far.asf:13: root position is beyond any length of motion" "$tdbn" convert --asf "$tmp/far.asf" --amc "$amc" --out "$out/x.bvh"
sed -e 's/:DEGREES/:RADIANS/' -e 's/thigh 90 0/thigh 1e308 0/' "$amc" > "$tmp/radians.amc"
refused "radians.amc:11: bone 'thigh' channel thigh.RX value '1e308' is beyond any angle of motion" "$tdbn" convert --asf "$asf" --amc "$tmp/radians.amc" --out "$out/x.bvh"
sed 's/root 1 2 3 0 90 0/root 1e308 2 3 0 90 0/' "$amc" > "$tmp/wide.amc"
refused "wide.amc:10: bone 'root' channel root.TX value '1e308' is beyond any length of motion" "$tdbn" convert --asf "$asf" --amc "$tmp/wide.amc" --out "$out/x.bvh"
refused "wide.amc:10: bone 'root' channel root.TX value '1e308'" "$tdbn" info "$asf" "$tmp/wide.amc"
# A length unit (ASF `length L`: 0.0254 / L metres) from a micrometre to a kilometre.
sed 's/length 0.5/length 1e-300/' "$asf" > "$tmp/units.asf"
refused "units.asf: a length unit of 2.54e+298 m is outside 1e-06..1000 m" "$tdbn" info "$tmp/units.asf"

# 5 and 11. Steps, units and argument errors: bounded where they enter, exit status 1, a clear message.
refused "--steps: 10000000 is more than the limit of 100000" "$tdbn" generate --model "$model" --steps 10000000 --out "$out/x.bvh"
refused "--steps: 'abc' is not a whole number" "$tdbn" generate --model "$model" --steps abc --out "$out/x.bvh"
refused "--bvh-unit: 1e-310 is less than the minimum of 1e-06" "$tdbn" generate --model "$model" --bvh-unit 1e-310 --out "$out/x.bvh"
refused "--bvh-unit: 0 is less than the minimum of 1e-06" "$tdbn" convert --asf "$asf" --bvh "$fixtures/tiny.bvh" --bvh-unit 0 --out "$out/x.amc"
refused "--threads: 0 is less than the minimum of 1" "$tdbn" train --data "$tmp" --out "$out/m.tdbn" --threads 0
refused "--seed: -1 is less than the minimum of 0" "$tdbn" train --data "$tmp" --out "$out/m.tdbn" --seed=-1
refused "--seed: '1.5' is not a whole number" "$tdbn" train --data "$tmp" --out "$out/m.tdbn" --seed 1.5
refused "--seed: '18446744073709551616' is more than the limit of 2^64-1" "$tdbn" train --data "$tmp" --out "$out/m.tdbn" --seed 18446744073709551616
refused "--stability-steps: 10000000 is more than the limit of 100000" "$tdbn" experiment --data "$tmp" --out "$out/e" --stability-steps 10000000
refused "--seeds: 'abc' is not a whole number" "$tdbn" experiment --data "$tmp" --out "$out/e" --seeds abc
refused "--model is required" "$tdbn" generate --out "$out/x.bvh"
refused "tdbn: error:" "$tdbn" nosuchcommand
refused "files is required" "$tdbn" info
# Out of memory is a message, not an abort (an address-space limit makes the allocation fail).
if [ "$sanitized" != 1 ]; then
    (ulimit -v 120000; exec timeout -s KILL 10 "$tdbn" generate --model "$model" --steps 100000 --out "$out/big.bvh" --csv "$out/big.csv") \
        > /dev/null 2> "$tmp/err"
    code=$?
    [ "$code" -eq 1 ] || fail "out of memory: exit status $code (want 1): $(cat "$tmp/err")"
    grep -q "tdbn: error: out of memory" "$tmp/err" || fail "out of memory message: $(cat "$tmp/err")"
    ls "$out" | grep -q . && fail "out of memory left $(ls "$out")"
fi

# 11. Inputs that are not regular files are refused at once, without blocking.
mkdir "$tmp/folder.asf"
refused "folder.asf: is a folder, not a file" "$tdbn" info "$tmp/folder.asf"
mkfifo "$tmp/pipe.amc" "$tmp/pipe.tdbn"
refused "pipe.amc: is not a regular file (a FIFO, socket or device)" "$tdbn" info "$asf" "$tmp/pipe.amc"
refused "pipe.tdbn: is not a regular file" "$tdbn" generate --model "$tmp/pipe.tdbn" --out "$out/x.bvh"
refused "folder.asf: is a folder, not a file" "$tdbn" generate --model "$model" --out "$tmp/folder.asf"

# 9. Several outputs: all or nothing.
refused "/nonexistent/x.amc: the folder /nonexistent does not exist" "$tdbn" generate --model "$model" --steps 20 --out "$out/ok.bvh" --amc /nonexistent/x.amc
mkdir "$tmp/data"
cp "$asf" "$tmp/data/tiny.asf"
for gait in walk:0.3 run:0.6; do
    awk -v w="${gait#*:}" 'BEGIN { printf ":FULLY-SPECIFIED\n:DEGREES\n"
        for (f = 1; f <= 40; ++f) printf "%d\nroot 0 10 0 %g 0 0\nthigh %g %g\nshin %g\nspine %g 0 0\n", f,
            5 * sin(w * f), 30 * sin(w * f), 10 * cos(w * f), 20 + 20 * sin(w * f + 1), 3 * cos(w * f) }' > "$tmp/data/${gait%:*}.amc"
done
cat > "$tmp/tiny.json" <<'EOF'
{"data": {"skeleton": "tiny.asf", "walk": ["walk.amc"], "run": ["run.amc"], "held_out_walk": [], "held_out_run": []},
 "features": {"parts": [{"name": "trunk", "bones": ["root", "spine"]}, {"name": "leg", "bones": ["hip", "thigh", "shin"]}]},
 "layer1": {"hidden": 4, "epochs": 2}, "layer2": {"epochs": 2, "frame_step": 1, "label_units": 3},
 "generation": {"seed_clip": "walk.amc", "seed_frames": [0, 1, 2]}}
EOF
refused "/nonexistent/c.csv: the folder /nonexistent does not exist" \
    "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$out/m.tdbn" --log /nonexistent/c.csv
mkdir -p "$tmp/keep"
works "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$tmp/keep/m.tdbn" --log "$tmp/keep/c.csv"
[ -s "$tmp/keep/m.tdbn" ] && [ -s "$tmp/keep/c.csv" ] || fail "train wrote no model or log"


# Issue 27. 1: an output that is not a regular file (a FIFO, a symbolic link to one, a device
# node made here when running as root) is refused with and without --force, and stays as it was.
mkfifo "$tmp/out.fifo"
ln -s "$tmp/out.fifo" "$tmp/link.fifo"
targets="$tmp/out.fifo $tmp/link.fifo"
if [ "$(id -u)" = 0 ] && mknod "$tmp/null.dev" c 1 3 2> /dev/null; then
    targets="$targets $tmp/null.dev"
else
    echo "not root (or mknod refused): the device-node output case is skipped"
fi
for t in $targets; do
    for force in "" --force; do
        refused "not a regular file (refused as an output" "$tdbn" generate --model "$model" --steps 20 --out "$t" $force
        refused "not a regular file (refused as an output" "$tdbn" generate --model "$model" --steps 20 --csv "$t" $force
        refused "not a regular file (refused as an output" "$tdbn" convert --asf "$asf" --amc "$amc" --out "$t" $force
        refused "not a regular file (refused as an output" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --csv "$t" $force
        refused "not a regular file (refused as an output" "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$t" $force
        refused "not a regular file (refused as an output" "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$out/m.tdbn" --log "$t" $force
    done
done
[ -p "$tmp/out.fifo" ] && [ -L "$tmp/link.fifo" ] || fail "a FIFO output was replaced"
[ ! -e "$tmp/null.dev" ] || [ -c "$tmp/null.dev" ] || fail "a device-node output was replaced"
# 11: the output's folder is checked before training (missing, or not a folder).
refused "$tmp/nowhere/m.tdbn: the folder $tmp/nowhere does not exist" "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$tmp/nowhere/m.tdbn"
refused "$tmp/keep/m.tdbn/x.tdbn: $tmp/keep/m.tdbn is not a folder" "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data" --out "$tmp/keep/m.tdbn/x.tdbn"
refused "--out $tmp/keep/m.tdbn: is a regular file, not a folder" "$tdbn" experiment --config "$tmp/tiny.json" --data "$tmp/data" --out "$tmp/keep/m.tdbn"
refused "given twice as an output" "$tdbn" generate --model "$model" --steps 20 --out "$out/a.bvh" --csv "$out/a.bvh"

# 3: values that cannot be motion, in every reader, name the file, line and channel.
sed 's/thigh 90 0/thigh 1e40 0/' "$amc" > "$tmp/angle.amc"
refused "angle.amc:11: bone 'thigh' channel thigh.RX value '1e40' is beyond any angle of motion" "$tdbn" info "$asf" "$tmp/angle.amc"
sed 's/shin 90/shin 2e6/' "$amc" > "$tmp/shin.amc"
refused "shin.amc:" "$tdbn" convert --asf "$asf" --amc "$tmp/shin.amc" --out "$out/x.bvh"
sed 's/root 1 2 3 0 90 0/root 1 2e6 3 0 90 0/' "$amc" > "$tmp/far.amc"
refused "far.amc:10: bone 'root' channel root.TY value '2e6' is beyond any length of motion" "$tdbn" info "$asf" "$tmp/far.amc"
awk 'NR == 1 { print; next } /^MOTION/ { m = 1 } m && NF > 6 && !done { $4 = "1e40"; done = 1 } { print }' "$fixtures/tiny.bvh" > "$tmp/angle.bvh"
refused "is beyond any angle of motion" "$tdbn" info "$tmp/angle.bvh"
sed 's/axis 0 0 90  XYZ/axis 0 0 1e40  XYZ/' "$asf" > "$tmp/axis.asf"
refused "axis.asf:28: axis angle is beyond any angle" "$tdbn" info "$tmp/axis.asf"
cp -r "$tmp/data" "$tmp/data3"
sed 's/^thigh \([^ ]*\) /thigh 1e40 /' "$tmp/data/walk.amc" > "$tmp/data3/walk.amc"
refused "walk.amc:5: bone 'thigh' channel thigh.RX value '1e40'" "$tdbn" train --quiet --config "$tmp/tiny.json" --data "$tmp/data3" --out "$out/m.tdbn"
sed 's/^lfemur \([^ ]*\) /lfemur 1e40 /' "$tmp/g.amc" > "$tmp/g40.amc"
grep -q "^lfemur 1e40" "$tmp/g40.amc" || fail "g40.amc: no lfemur line to change"
refused "channel lfemur.RX value '1e40' is beyond any angle of motion" "$tdbn" analyze --model "$model" --amc "$tmp/g40.amc"

# 4: configuration values beyond the model file's ranges are refused before any training.
for kv in 'generation:temperature:1e39' 'layer2:feature_temperature:1e308' 'layer2:feature_temperature:200' \
          'sesm:gain:1e308' 'layer1:temperature_initial:1e308' 'features:sd_guard:1e308' 'features:sd_guard:2e6'; do
    section=${kv%%:*}; rest=${kv#*:}; key=${rest%%:*}; value=${rest#*:}
    sed "s/\"$section\": {/\"$section\": {\"$key\": $value, /" "$tmp/tiny.json" > "$tmp/range.json"
    grep -q "\"$key\": $value" "$tmp/range.json" || { printf '{"%s": {"%s": %s}}\n' "$section" "$key" "$value" > "$tmp/range.json"; }
    refused "config.$section.$key" "$tdbn" train --quiet --config "$tmp/range.json" --data "$tmp/data" --out "$out/m.tdbn"
    [ "$section" = generation ] && refused "config.$section.$key" "$tdbn" experiment --config "$tmp/range.json" --data "$tmp/data" --out "$out/e"
done

# 5: a gait name that reads as a number is refused in every form.
for name in 1e0 0e0 nan inf NaN 12 1e999; do
    refused "gait name '$name' reads as a number" "$tdbn" train --quiet --data "$tmp/data" --skeleton tiny.asf --gait "$name=walk.amc" --gait run=run.amc --out "$out/m.tdbn"
done

# 10: clear messages: a number beyond a double, a key given twice, a path that is not UTF-8.
sed 's/"hidden": 4/"hidden": 1e400/' "$tmp/tiny.json" > "$tmp/huge.json"
refused "huge.json:3: the number '1e400' is beyond the range of a double" "$tdbn" train --quiet --config "$tmp/huge.json" --data "$tmp/data" --out "$out/m.tdbn"
sed 's/"layer1": {"hidden": 4, "epochs": 2},/"layer1": {"hidden": 4, "epochs": 2}, "layer1": {"hidden": 5},/' "$tmp/tiny.json" > "$tmp/twice.json"
refused "twice.json:3: the key 'layer1' is given twice in one object" "$tdbn" train --quiet --config "$tmp/twice.json" --data "$tmp/data" --out "$out/m.tdbn"
bad=$(printf 'w\377.amc')
cp "$tmp/data/walk.amc" "$tmp/data/$bad"
refused "is not valid UTF-8" "$tdbn" train --quiet --data "$tmp/data" --skeleton tiny.asf --gait "walk=$bad" --gait run=run.amc --out "$out/m.tdbn"
printf 'HIERARCHY\nROOT hips\n{\n  OFFSET 0 0 0\n  CHANNELS 3 Xrotation\n' > "$tmp/broken.bvh"
refused "broken.bvh:" "$tdbn" analyze --model "$model" --bvh "$tmp/broken.bvh"
grep -q -- "--asf" "$tmp/err" && fail "a BVH syntax error ends with the --asf hint: $(cat "$tmp/err")"

# 13: inputs that were accepted silently.
refused "is listed in the training clips of 'walk' and in the training clips of 'run'" "$tdbn" train --quiet --data "$tmp/data" --skeleton tiny.asf --gait walk=walk.amc --gait run=walk.amc --out "$out/m.tdbn"
refused "is listed in the training clips of 'walk' twice" "$tdbn" train --quiet --data "$tmp/data" --skeleton tiny.asf --gait walk=walk.amc,walk.amc --gait run=run.amc --out "$out/m.tdbn"
refused "and in the held-out clips of 'walk'" "$tdbn" train --quiet --data "$tmp/data" --skeleton tiny.asf --gait walk=walk.amc --gait run=run.amc --held-out walk=walk.amc --out "$out/m.tdbn"
sed 's/"seed_frames": \[0, 1, 2\]/"seed_frames": [2, 1, 0]/' "$tmp/tiny.json" > "$tmp/order.json"
refused "config.data.seed_frames must be in increasing order" "$tdbn" train --quiet --config "$tmp/order.json" --data "$tmp/data" --out "$out/m.tdbn"
sed 's/"seed_frames": \[0, 1, 2\]/"seed_frames": [0, 1, 1]/' "$tmp/tiny.json" > "$tmp/order.json"
refused "config.data.seed_frames must be in increasing order" "$tdbn" train --quiet --config "$tmp/order.json" --data "$tmp/data" --out "$out/m.tdbn"
sed 's/"hidden": 4/"hidden": 4.5/' "$tmp/tiny.json" > "$tmp/half.json"
refused "config.layer1.hidden must be a whole number, not '4.5'" "$tdbn" train --quiet --config "$tmp/half.json" --data "$tmp/data" --out "$out/m.tdbn"
sed 's/"seed_frames": \[0, 1, 2\]/"seed_frames": [0, 1.5, 2]/' "$tmp/tiny.json" > "$tmp/half.json"
refused "must list whole numbers, not '1.5'" "$tdbn" train --quiet --config "$tmp/half.json" --data "$tmp/data" --out "$out/m.tdbn"
refused "--commands: an empty script" "$tdbn" generate --model "$model" --steps 20 --out "$out/x.bvh" --commands ""
refused "--travel: empty" "$tdbn" generate --model "$model" --steps 20 --out "$out/x.bvh" --travel ""

# 14: a 2 GB AMC whose 350 KB of text are followed by NUL bytes (a sparse file) is streamed
# and refused at the first bad line, within the 1 GB address-space limit of `refused`.
awk 'BEGIN { printf ":FULLY-SPECIFIED\n:DEGREES\n"
    for (f = 1; f <= 7000; ++f) printf "%d\nroot 0 10 0 0 0 0\nthigh 1 2\nshin 3\nspine 0 0 0\n", f }' > "$tmp/nul.amc"
lines=$(wc -l < "$tmp/nul.amc")
if truncate -s 2147483000 "$tmp/nul.amc" 2> /dev/null; then
    refused "nul.amc:$((lines + 1)): binary data (NUL byte) in a text file" "$tdbn" info "$asf" "$tmp/nul.amc"
else
    echo "truncate failed: the 2 GB AMC case is skipped"
fi
rm -f "$tmp/nul.amc"


# 7: a contact-sheet viewer that hangs is stopped at --viewer-timeout, with what it started;
# the report is written without the sheet, saying why (with the CMU data: about 20 s).
if [ -f "$cmu/35/35.asf" ]; then
    printf '#!/bin/sh\nsleep 600 & sleep 600\n' > "$tmp/hang.sh"; chmod +x "$tmp/hang.sh"
    (exec timeout -s KILL 180 "$tdbn" experiment --config "$fixtures/quick.json" --data "$cmu/35" --seeds 1 --no-root-motion \
        --viewer "$tmp/hang.sh" --viewer-timeout 1 --out "$tmp/exp7") > "$tmp/stdout" 2> "$tmp/err" \
        || fail "experiment with a hung viewer: exit $?: $(tail -3 "$tmp/err")"
    grep -q "was not drawn: .*hang.sh failed (the child process did not finish within its time limit of 1 s" "$tmp/exp7/report.md" \
        || fail "the report does not say the sheet's viewer was stopped: $(grep -i sheet "$tmp/exp7/report.md")"
    [ ! -e "$tmp/exp7/fig5_contact_sheet.png" ] || fail "a contact sheet from a stopped viewer"
    sleep 0.2
    pgrep -f "$tmp/hang.sh" > /dev/null && fail "the hung viewer still runs"
    pgrep -f "^sleep 600$" > /dev/null && fail "what the hung viewer started still runs: $(pgrep -af "^sleep 600$")"
else
    echo "CMU data not found: the hung contact-sheet viewer is not checked"
fi

# 8: the total cost of `analyze` is bounded (20 frames said to be at 0.05 fps are 15,200 model
# steps: x 2 gaits x --rollout 1000 are 3e7 model steps, beyond 2e7).
refused "model steps, more than the limit of 2e+07 (give a smaller --rollout" "$tdbn" analyze --model "$model" --amc "$tmp/g.amc" --fps 0.05 --rollout 1000

# 8. A temporary left by a killed process is removed when the path is written again; the
# content is synced to the disk before the rename.
dead=$(sh -c 'echo $$')
echo "half a file" > "$tmp/keep/g.bvh.tmp-$dead"
works "$tdbn" generate --model "$model" --steps 20 --out "$tmp/keep/g.bvh"
[ ! -e "$tmp/keep/g.bvh.tmp-$dead" ] || fail "the temporary of a dead process was left behind"
grep -q "Frames: 20" "$tmp/keep/g.bvh" || fail "generate after a stale temporary"
if command -v strace > /dev/null && strace -o /dev/null true 2> /dev/null; then
    ASAN_OPTIONS=detect_leaks=0 strace -f -e trace=fsync,rename -o "$tmp/trace" "$tdbn" generate --model "$model" --steps 20 --out "$tmp/keep/s.bvh" > /dev/null \
        || fail "generate under strace"
    awk '/fsync\(/ { synced = 1 } /rename\(.*s\.bvh\.tmp-/ { renamed = 1; ok = synced } END { exit !(renamed && ok) }' "$tmp/trace" \
        || fail "no fsync before the rename: $(cat "$tmp/trace")"
else
    echo "strace is not usable here: the fsync-before-rename order is not checked"
fi
ls "$tmp/keep" | grep -q "tmp-" && fail "temporary files left behind: $(ls "$tmp/keep")"

# 7. A kill -9 of `tdbn experiment` takes its training child with it (with the CMU data;
# TDBN_REQUIRE_DATA=1 makes its absence a failure).
if [ ! -f "$cmu/35/35.asf" ]; then
    [ "${TDBN_REQUIRE_DATA:-0}" != 1 ] || fail "CMU data not found in $cmu (TDBN_REQUIRE_DATA=1)"
    echo "CMU data not found: the kill -9 of tdbn experiment is not checked"
else
    "$tdbn" experiment --config "$fixtures/quick.json" --data "$cmu/35" --seeds 1 --no-root-motion --out "$tmp/exp" > /dev/null 2>&1 &
    parent=$!
    child=""
    i=0
    while [ -z "$child" ] && [ $i -lt 600 ] && kill -0 $parent 2> /dev/null; do
        child=$(pgrep -P $parent | head -1); i=$((i + 1)); sleep 0.05
    done
    [ -n "$child" ] || fail "tdbn experiment started no training child"
    kill -9 $parent; wait $parent 2> /dev/null
    sleep 1
    state=$(awk '{ print $3 }' "/proc/$child/stat" 2> /dev/null)
    [ -z "$state" ] || [ "$state" = Z ] || { kill -9 "$child"; fail "the training child ($child, state $state) outlived its parent"; }
    sleep 3
    ls "$tmp/exp/models" 2> /dev/null | grep -q "seed1\.\(tdbn\|json\)$" && fail "a model was written after the parent was killed"
fi

# 10 and 11. The viewer: its own options, missing data, a full disk, existing frames.
if [ -n "$viewer" ]; then
    unset DISPLAY
    refused "--frames: 'abc' is not a whole number" "$viewer" --headless --frames abc --out "$out/f"
    refused "--frames: 2000000000 is more than the limit of 1000000" "$viewer" --headless --frames 2000000000 --out "$out/f"
    refused "--size: '100000x100000' is not WxH" "$viewer" --headless --frames 2 --size 100000x100000 --out "$out/f"
    refused "--data /nonexistent: no such folder" "$viewer" --headless --frames 2 --data /nonexistent --out "$out/f"
    refused "pipe.tdbn: is not a regular file" "$viewer" --headless --frames 2 --model "$tmp/pipe.tdbn" --out "$out/f"
    # A full disk (a file size limit; SIGXFSZ ignored, so writes fail with EFBIG): one message.
    rm -rf "$out"; mkdir "$out"
    (trap '' XFSZ; ulimit -f 1; exec timeout -s KILL 60 "$viewer" --headless --frames 10 --size 160x120 --no-video --out "$out/f") \
        > /dev/null 2> "$tmp/err"
    code=$?
    [ "$code" -eq 1 ] || fail "headless on a full disk: exit status $code: $(cat "$tmp/err")"
    [ "$(grep -c "error" "$tmp/err")" -eq 1 ] && ! grep -q "libpng" "$tmp/err" || fail "headless on a full disk: not one message: $(cat "$tmp/err")"
    grep -q "frame_0000[0-9].png: write failed: File too large" "$tmp/err" || fail "headless on a full disk: $(cat "$tmp/err")"
    ls "$out/f" | grep -q . && fail "headless on a full disk left $(ls "$out/f")"

    # Issue 27. 2 and 9: the viewer's outputs follow the same rules, checked before any frame
    # (headless and windowed): an existing file only with --force, a FIFO never, a missing
    # folder at once (no frames left in --out).
    echo "keep" > "$tmp/shot.png"; echo "keep" > "$tmp/log.csv"
    for mode in --headless ""; do
        refused "shot.png: already exists (use --force to overwrite)" "$viewer" $mode --frames 2 --size 160x120 --no-video --out "$out/f" --screenshot "$tmp/shot.png"
        refused "log.csv: already exists (use --force to overwrite)" "$viewer" $mode --frames 2 --size 160x120 --no-video --out "$out/f" --frame-log "$tmp/log.csv"
        refused "out.fifo: is a FIFO, not a regular file" "$viewer" $mode --frames 2 --force --size 160x120 --no-video --out "$out/f" --frame-log "$tmp/out.fifo"
        refused "the folder $tmp/nowhere does not exist" "$viewer" $mode --frames 2 --size 160x120 --no-video --out "$out/f" --screenshot "$tmp/nowhere/s.png"
        refused "--frames: 0 is less than the minimum of 1" "$viewer" $mode --frames 0 --out "$out/f"
    done
    refused "shot.png: already exists (use --force to overwrite)" "$viewer" --contact-sheet "$tmp/shot.png"
    refused "out.fifo: is a FIFO, not a regular file" "$viewer" --contact-sheet "$tmp/out.fifo" --force
    [ "$(cat "$tmp/shot.png")" = keep ] && [ "$(cat "$tmp/log.csv")" = keep ] || fail "the viewer replaced an output without --force"
    refused "--clip-asf $asf: given without --clip" "$viewer" --headless --frames 2 --out "$out/f" --clip-asf "$asf"
    refused "--export-dir $tmp/shot.png: is a regular file, not a folder" "$viewer" --headless --frames 2 --out "$out/f" --export-dir "$tmp/shot.png"
    works "$viewer" --headless --frames 2 --size 160x120 --no-video --out "$tmp/shots" --screenshot "$tmp/shot.png" --frame-log "$tmp/log.csv" --force
    [ "$(cat "$tmp/shot.png")" != keep ] && head -1 "$tmp/log.csv" | grep -q "^frame,step" || fail "--force did not replace the screenshot and the frame log"
    # 6: --force into a frame folder replaces the earlier run's frames as a whole.
    works "$viewer" --headless --frames 6 --size 160x120 --no-video --out "$tmp/frames6"
    works "$viewer" --headless --frames 2 --size 160x120 --no-video --out "$tmp/frames6" --force
    [ "$(ls "$tmp/frames6" | grep -c '^frame_.*\.png$')" -eq 2 ] || fail "--force left stale frames: $(ls "$tmp/frames6")"
    [ -z "$(ls -A "$tmp/frames6" | grep -v '^frame_0000[01]\.png$')" ] || fail "a frame folder holds more: $(ls -A "$tmp/frames6")"
    # Existing frames are kept unless --force.
    works "$viewer" --headless --frames 2 --size 160x120 --no-video --out "$tmp/frames"
    rm -rf "$out"; mkdir "$out"
    cp -r "$tmp/frames" "$tmp/frames0"
    refused "frames: already holds frame_00000.png from an earlier run (use --force to overwrite)" \
        "$viewer" --headless --frames 2 --size 160x120 --no-video --out "$tmp/frames"
    diff -r "$tmp/frames" "$tmp/frames0" > /dev/null || fail "existing frames changed without --force"
    works "$viewer" --headless --frames 2 --size 160x120 --no-video --out "$tmp/frames" --force
fi
echo "hostile_input: all checks passed"
