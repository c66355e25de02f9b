#!/usr/bin/env bash
# Set-up, build, and the main job: the viewer with the bundled model when a display is present,
# otherwise the headless demo; before those exist, `tdbn info` on the CMU data it finds.
set -euo pipefail
cd "$(dirname "$0")/.."

bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j "$(nproc)"

data=""
for d in data/cmu ../shared/data/cmu; do
    if [ -f "$d/35/35.asf" ]; then data="$d"; break; fi
done
if [ -n "$data" ]; then
    ./build/cli/tdbn info "$data/35/35.asf" "$data/35/35_01.amc" | head -20
else
    echo "No CMU data found: run scripts/get-cmu-data.sh to fetch subject 35 into data/cmu/."
fi
