#!/bin/sh
# The install as a new user meets it: `cmake --install` into a temporary prefix; from another
# folder, with no paths given, the installed `tdbn generate` and `tdbn-viewer --headless` find
# their bundled data, and say where they looked when it is missing; examples/embed configures and
# builds against the prefix and prints the root height `tdbn generate --csv` records; every
# installed header compiles on its own; the installed Python module imports from the prefix.
# Arguments: the build folder, the source folder, cmake, the C++ compiler, whether the Python
# module was built (ON/OFF).
set -u
build="$1"; src="$2"; cmake="$3"; cxx="$4"; python="$5"
tmp=$(mktemp -d); trap 'rm -rf "$tmp"' EXIT
fail() { echo "FAIL: $*"; exit 1; }
prefix="$tmp/prefix"

"$cmake" --install "$build" --prefix "$prefix" > "$tmp/install.txt" || { cat "$tmp/install.txt"; fail "cmake --install"; }
for f in bin/tdbn bin/tdbn-viewer share/tdbn/models/original.tdbn share/tdbn/shaders/body.vert \
         include/tdbn/models/tdbn.h include/tdbn/synthesis/gait_generator.h lib/libtdbn_runtime.a \
         lib/libtdbn_lab.a lib/cmake/tdbn/tdbnConfig.cmake lib/cmake/tdbn/tdbnConfigVersion.cmake \
         lib/cmake/tdbn/tdbnTargets.cmake; do
    [ -e "$prefix/$f" ] || fail "not installed: $f"
done
# The bundled models are the repository's, byte for byte.
for m in "$src"/assets/models/*.tdbn; do
    cmp -s "$m" "$prefix/share/tdbn/models/$(basename "$m")" || fail "installed $(basename "$m") differs"
done

# From another folder, no paths: the tools find their data from their own location.
mkdir "$tmp/elsewhere"; cd "$tmp/elsewhere" || fail "cd"
"$prefix/bin/tdbn" generate --model original --commands "walk@0,run@100" --steps 160 --csv g.csv > gen.txt 2>&1 \
    || fail "installed tdbn generate --model original: $(cat gen.txt)"
[ "$(wc -l < g.csv)" -eq 161 ] || fail "generated CSV should have a header and 160 rows"
cmp -s g.csv /dev/null && fail "empty CSV"
"$prefix/bin/tdbn-viewer" --headless --frames 3 --size 160x90 --no-video --out frames > view.txt 2>&1 \
    || fail "installed tdbn-viewer --headless: $(cat view.txt)"
[ -s frames/frame_00002.png ] || fail "the headless viewer wrote no frames: $(ls frames 2>&1)"

# A model that is nowhere: the tool says where it looked, the install's folder first (a tool
# built from a checkout falls back on the checkout's models).
if "$prefix/bin/tdbn" generate --model nonesuch --csv x.csv 2> err.txt; then fail "generate of a missing model succeeded"; fi
grep -q "nonesuch: no such model file, nor a bundled model (looked for $prefix/share/tdbn/models/nonesuch.tdbn" err.txt \
    || fail "generate does not say where it looked: $(cat err.txt)"
[ ! -e x.csv ] || fail "a refused generate wrote its output"

# The engine as a library: examples/embed against the prefix prints what generate records.
"$cmake" -S "$src/examples/embed" -B embed -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_CXX_COMPILER="$cxx" \
    -DCMAKE_BUILD_TYPE=Release > embed_configure.txt 2>&1 || fail "embed configure: $(cat embed_configure.txt)"
"$cmake" --build embed > embed_build.txt 2>&1 || fail "embed build: $(cat embed_build.txt)"
./embed/tdbn-embed "$prefix/share/tdbn/models/original.tdbn" "walk@0,run@100" 160 > embed.csv || fail "tdbn-embed"
col=$(head -1 g.csv | tr ',' '\n' | grep -n '^root.TY$' | cut -d: -f1)
[ -n "$col" ] || fail "no root.TY column in the CSV"
cut -d, -f1,"$col" g.csv | tail -n +2 > expected.csv
tail -n +2 embed.csv > got.csv
cmp -s expected.csv got.csv || fail "tdbn-embed's root heights differ from tdbn generate --csv: $(diff expected.csv got.csv | head -5)"
# Its default model is the install's bundled original.
./embed/tdbn-embed > default.csv || fail "tdbn-embed with no arguments"
[ "$(wc -l < default.csv)" -eq 301 ] || fail "tdbn-embed's default run should print 300 steps"

# Every public header compiles on its own with the package's include folder alone.
(cd "$prefix/include/tdbn" && find . -name '*.h' | sed 's|^\./||' | sort) > headers.txt
n=$(wc -l < headers.txt)
[ "$n" -gt 50 ] || fail "only $n headers installed"
xargs -P "$(nproc)" -I{} sh -c 'printf "#include \"%s\"\n" "$1" | "$2" -std=c++20 -fsyntax-only -DEIGEN_MPL2_ONLY \
    -I"$3/include/tdbn" -I/usr/include/eigen3 -x c++ - 2> /dev/null || echo "$1"' sh {} "$cxx" "$prefix" < headers.txt > bad_headers.txt
[ -s bad_headers.txt ] && fail "headers that do not compile on their own: $(tr '\n' ' ' < bad_headers.txt)"

# The Python module is installed with the rest and imports from the prefix.
if [ "$python" = ON ]; then
    site=$(find "$prefix" -name 'tdbn*.so' -path '*dist-packages*' -exec dirname {} \; | head -1)
    [ -n "$site" ] || fail "the Python module is not installed"
    PYTHONPATH="$site" /usr/bin/python3 -c "
import tdbn
m = tdbn.load('$prefix/share/tdbn/models/original.tdbn')
v, names = m.generate(commands='walk@0,run@100', steps=160)
assert v.shape == (160, len(names)), v.shape
" || fail "the installed Python module"
fi
# The Debian package holds the tools, models, shaders, headers, libraries and the CMake package.
cpack=$(dirname "$cmake")/cpack
if [ -x "$cpack" ] && command -v dpkg-deb > /dev/null; then
    "$cpack" -G DEB -B "$tmp/deb" --config "$build/CPackConfig.cmake" > cpack.txt 2>&1 || fail "cpack -G DEB: $(tail -5 cpack.txt)"
    deb=$(ls "$tmp"/deb/tdbn_*.deb 2> /dev/null | head -1)
    [ -n "$deb" ] || fail "cpack wrote no .deb: $(tail -5 cpack.txt)"
    dpkg-deb -c "$deb" > contents.txt || fail "dpkg-deb -c"
    for f in ./usr/bin/tdbn ./usr/bin/tdbn-viewer ./usr/share/tdbn/models/original.tdbn ./usr/share/tdbn/shaders/body.frag \
             ./usr/include/tdbn/models/tdbn.h ./usr/lib/libtdbn_runtime.a ./usr/lib/cmake/tdbn/tdbnConfig.cmake \
             ./usr/lib/cmake/tdbn/tdbnTargets.cmake; do
        grep -q " $f\$" contents.txt || fail "the package lacks $f"
    done
    dpkg-deb -f "$deb" Depends | grep -q "libeigen3-dev" || fail "the package does not depend on Eigen: $(dpkg-deb -f "$deb" Depends)"
    dpkg-deb -f "$deb" Depends | grep -q "libglfw3" || fail "the package does not depend on GLFW: $(dpkg-deb -f "$deb" Depends)"
fi
echo "install: all checks passed ($n headers)"
