#!/usr/bin/env bash
# Set-up, build, and the main job: with a display, tdbn-viewer with the bundled models; without
# one, the headless demo: the viewer renders offscreen (OSMesa) the four bundled variants walking,
# running and walking again (300 steps at 40 Hz) as PNG frames (and an MP4 when ffmpeg is
# installed), plus the transition contact sheet, the same for the bundled model of gaits and styles
# (walk normal, walk exhausted, run active), and the command line writes the motion as BVH (opens
# in Blender), AMC and CSV. Everything goes under results/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
source scripts/build_env.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release "${TDBN_CMAKE_LAUNCHER[@]}"
cmake --build build -j "$(nproc)" --target apps   # the tools only: scripts/test.sh builds the rest

if [ -n "${DISPLAY:-}" ] && [ -x build/viewer/tdbn-viewer ]; then
    echo "starting tdbn-viewer (W walk, R run, space pause, F12 screenshot, Esc quit)"
    exec ./build/viewer/tdbn-viewer "$@"
fi
echo "no display: running the headless demo instead of the viewer"

out=results/demo
mkdir -p "$out"
if [ -x build/viewer/tdbn-viewer ]; then
    ./build/viewer/tdbn-viewer --headless --side-by-side --ui --commands "walk@0,run@100,walk@200" --frames 300 \
        --size 1280x720 --out "$out/frames" --force
    ./build/viewer/tdbn-viewer --contact-sheet "$out/contact_sheet.png" --force
    echo "headless frames: $out/frames/frame_00000.png .. frame_00299.png; contact sheet: $out/contact_sheet.png"
    # The bundled model of gaits and styles (Bandai Namco dataset-2): walk normal, walk exhausted,
    # run active.
    styles=(--model assets/models/bandai_styles.tdbn --commands "walk+normal@0,walk+exhausted@100,run+active@200")
    ./build/viewer/tdbn-viewer --headless --ui "${styles[@]}" --frames 300 --size 1280x720 \
        --out "$out/styles_frames" --force
    ./build/viewer/tdbn-viewer --contact-sheet "$out/styles_contact_sheet.png" "${styles[@]}" --force
    echo "gaits and styles: $out/styles_frames/; contact sheet: $out/styles_contact_sheet.png"
fi
./build/cli/tdbn generate --model assets/models/original.tdbn --commands "walk@0,run@100,walk@200" \
    --steps 300 --out "$out/walk_run_walk.bvh" --amc "$out/walk_run_walk.amc" --csv "$out/walk_run_walk.csv" --force
echo "demo motion written to $out/ (walk_run_walk.bvh: centimetres, Y up, 40 fps)"

for d in data/cmu ../shared/data/cmu; do
    if [ -f "$d/35/35.asf" ]; then
        ./build/cli/tdbn info "$d/35/35.asf" "$d/35/35_01.amc" | head -3
        break
    fi
done
