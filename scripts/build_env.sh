# Sourced by scripts/run.sh and scripts/test.sh: compile through ccache when it is installed, so a
# second build of the same sources (another clone, the other pass) takes seconds. Paths are taken
# relative to the checkout, so clones in other folders share the cache.
TDBN_CMAKE_LAUNCHER=()
if command -v ccache >/dev/null 2>&1; then
    export CCACHE_BASEDIR="$PWD"
    # Precompiled headers: ccache needs these to cache the sources that use them.
    export CCACHE_SLOPPINESS=pch_defines,time_macros,include_file_mtime,include_file_ctime
    TDBN_CMAKE_LAUNCHER=(-DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
