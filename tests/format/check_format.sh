#!/bin/sh
# Fails, naming each file, when a C++ file is not as clang-format formats it (.clang-format at the
# top of the tree) or has a line over 100 characters (which clang-format cannot always break, as
# in a long string literal).
#   check_format.sh CLANG_FORMAT SOURCE_DIR [FILE ...]
# Without FILE arguments it checks every *.cpp and *.h that git tracks under SOURCE_DIR.
set -u
clang_format=$1
source_dir=$2
shift 2
cd "$source_dir" || exit 1
if [ $# -eq 0 ]; then
    set -- $(git ls-files '*.cpp' '*.h')
fi
[ $# -gt 0 ] || { echo "check_format: no C++ files found under $source_dir" >&2; exit 1; }
bad=0
# One clang-format process for all the files; only when it refuses are they checked one by one.
all_formatted=1
"$clang_format" --style=file --dry-run --Werror "$@" >/dev/null 2>&1 || all_formatted=0
for f in "$@"; do
    if [ $all_formatted -eq 0 ] && ! "$clang_format" --style=file --dry-run --Werror "$f" >/dev/null 2>&1; then
        echo "$f: not formatted as clang-format formats it (run: $clang_format -i $f)" >&2
        bad=1
    fi
    width=$(LC_ALL=C.UTF-8 wc -L < "$f")
    if [ "$width" -gt 100 ]; then
        echo "$f: a line of $width characters (at most 100)" >&2
        bad=1
    fi
done
[ $bad -eq 0 ] && echo "check_format: $# files formatted, no line over 100 characters"
exit $bad
