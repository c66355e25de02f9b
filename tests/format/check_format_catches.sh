#!/bin/sh
# The format check itself: it passes on a formatted file and fails on an unformatted one and on a
# file whose only fault is a 150-column line (a string literal clang-format leaves as it is).
set -u
check=$1
clang_format=$2
dir=$(mktemp -d)
trap 'rm -rf "$dir"' EXIT
cp "$(dirname "$0")/../../.clang-format" "$dir/"
printf 'int f() { return 1; }\n' > "$dir/good.cpp"
printf 'int   f( ) {return 1;}\n' > "$dir/messy.cpp"
long=$(printf '%0140d' 0)
printf 'const char* s = "%s";\n' "$long" > "$dir/long.cpp"
fail=0
sh "$check" "$clang_format" "$dir" good.cpp || { echo "FAIL: a formatted file was refused"; fail=1; }
if sh "$check" "$clang_format" "$dir" messy.cpp 2>/dev/null; then echo "FAIL: an unformatted file passed"; fail=1; fi
if sh "$check" "$clang_format" "$dir" long.cpp 2>/dev/null; then echo "FAIL: a 150-column line passed"; fail=1; fi
"$clang_format" --style=file --dry-run --Werror "$dir/long.cpp" 2>/dev/null ||
    echo "note: clang-format itself also refuses long.cpp"
[ $fail -eq 0 ] && echo "check_format_catches: passed"
exit $fail
