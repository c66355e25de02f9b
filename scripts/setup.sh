#!/usr/bin/env bash
# Installs every Debian 12 package the project builds, tests and runs with.
# Idempotent: packages already present are skipped; nothing is fetched when all are there.
set -euo pipefail

packages=(
    build-essential cmake ninja-build pkg-config git ccache
    libeigen3-dev nlohmann-json3-dev libcli11-dev doctest-dev libstb-dev
    libglfw3-dev libglm-dev libimgui-dev libfreetype-dev libosmesa6-dev libpng-dev libgl-dev
    xvfb xauth xdotool
    pybind11-dev python3-dev python3-numpy python3-pytest
    clang-14 libclang-rt-14-dev clang-format-14
)

# One dpkg-query for all of them (one a package took 3 s on a loaded machine); a package dpkg does
# not know is not printed, so it counts as missing.
installed=$(dpkg-query -W -f='${Package} ${Status}\n' "${packages[@]}" 2>/dev/null |
            awk '$NF == "installed" && $(NF - 1) == "ok" { sub(/:.*/, "", $1); print $1 }' || true)
missing=()
for p in "${packages[@]}"; do
    if ! grep -qxF "$p" <<< "$installed"; then
        missing+=("$p")
    fi
done

if [ ${#missing[@]} -eq 0 ]; then
    echo "setup: all ${#packages[@]} packages present"
    exit 0
fi

echo "setup: installing ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
    command -v sudo >/dev/null || { echo "setup: need root (or sudo) to install: ${missing[*]}" >&2; exit 1; }
    SUDO="sudo"
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
