#!/bin/bash
# The repository stands alone: no tracked file names a path into the developers' folder beside it
# (the pattern is put together below, so that this file does not name it either), and
# every cited project document (theory.md, cases.md, conventions.md) is cited as docs/<name> and exists.
# Reads the tracked files with git grep (well under a second). Skipped (77) outside a git checkout.
set -u
src=${SGF_SOURCE_DIR:-$(cd "$(dirname "$0")/../.." && pwd)}
git -C "$src" rev-parse --git-dir > /dev/null 2>&1 || { echo "not a git checkout: skipped"; exit 77; }
self=':!tests/regression/standsAlone.sh'
beside=sha; beside=${beside}red
fail=0
if out=$(git -C "$src" grep -nE "\\.\\./$beside/|/work/$beside" -- . "$self"); then
    echo "paths outside the repository:"; echo "$out"; fail=1
fi
for name in theory cases conventions; do
    cited=$(git -C "$src" grep -nE "\b$name\.md" -- . "$self")
    [ -z "$cited" ] && continue
    if [ ! -f "$src/docs/$name.md" ]; then
        echo "$name.md is cited but docs/$name.md does not exist:"; echo "$cited"; fail=1
    fi
    if bare=$(echo "$cited" | grep -vE "docs/$name\.md"); then
        echo "$name.md cited without docs/:"; echo "$bare"; fail=1
    fi
done
[ $fail = 0 ] && echo "stands alone"
exit $fail
