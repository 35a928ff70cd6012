#!/bin/bash
# Every C++ file of the suite is laid out as .clang-format says (Debian's clang-format 14).
# To fix a file: clang-format-14 -i FILE
set -u
cf=$(command -v clang-format-14 || command -v clang-format) || { echo "SKIP: clang-format-14 not installed"; exit 77; }
cd "${SGF_SOURCE_DIR:?}" || exit 1
git rev-parse --git-dir >/dev/null 2>&1 || { echo "SKIP: not a git checkout"; exit 77; }
mapfile -t files < <(git ls-files -co --exclude-standard '*.C' '*.H')
if out=$("$cf" --dry-run --Werror "${files[@]}" 2>&1); then
    echo "every C++ file is formatted (${#files[@]} files)"; exit 0
fi
grep -oE '^[^:]+\.[CH]' <<<"$out" | sort -u | sed 's/^/not formatted: /; s/$/   (clang-format-14 -i FILE)/'
exit 1
