#!/usr/bin/env bash
# Set-up, build, and the main job. Until the viewer lands (issues 4 and 5) the main job is the
# command-line demo: the bundled original model walks, runs and walks again (300 steps at 40 Hz),
# written as BVH (opens in Blender), AMC and CSV under results/demo/.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"

out=results/demo
mkdir -p "$out"
./build/cli/tdbn generate --model assets/models/original.tdbn --commands "walk@0,run@100,walk@200" \
    --steps 300 --out "$out/walk_run_walk.bvh" --amc "$out/walk_run_walk.amc" --csv "$out/walk_run_walk.csv" --force
echo "demo motion written to $out/ (walk_run_walk.bvh: centimetres, Y up, 40 fps)"

for d in data/cmu ../shared/data/cmu; do
    if [ -f "$d/35/35.asf" ]; then
        ./build/cli/tdbn info "$d/35/35.asf" "$d/35/35_01.amc" | head -3
        break
    fi
done
