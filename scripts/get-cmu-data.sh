#!/usr/bin/env bash
# Fetches the CMU subject-35 files of the reference split (and the held-out ones) from
# mocap.cs.cmu.edu into data/cmu/35/ (ignored by git). The data is free to use; cite:
#   The data used in this project was obtained from mocap.cs.cmu.edu.
#   The database was created with funding from NSF EIA-0196217.
set -euo pipefail
cd "$(dirname "$0")/.."
base="http://mocap.cs.cmu.edu/subjects/35"
mkdir -p data/cmu/35
fetch() {
    local name="$1"
    if [ -s "data/cmu/35/$name" ]; then echo "have $name"; return; fi
    echo "fetching $name"
    curl -fsSL "$base/$name" -o "data/cmu/35/$name.part" && mv "data/cmu/35/$name.part" "data/cmu/35/$name"
}
fetch 35.asf
for n in 01 02 03 04 05 06 07 08 09 10 11 12 13 17 18 20 21 22 23; do fetch "35_$n.amc"; done
echo "data/cmu/35 ready; train with: ./build/cli/tdbn train --config configs/paper.json --data data/cmu/35"
