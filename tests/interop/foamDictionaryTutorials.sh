#!/bin/bash
# Every dictionary shipped in tutorials/ is read by Debian's real foamDictionary (-expand),
# so users' OpenFOAM tools accept our files.
set -u
command -v foamDictionary >/dev/null || { echo "SKIP: foamDictionary not installed (apt-get install openfoam)"; exit 77; }
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
fail=0; n=0
while IFS= read -r f; do
    n=$((n + 1))
    if out=$(cd "$(dirname "$f")" && foamDictionary -expand "$(basename "$f")" 2>&1 >/dev/null); then
        echo "ok   ${f#$SGF_SOURCE_DIR/}"
    else
        echo "FAIL ${f#$SGF_SOURCE_DIR/}"; echo "$out" | tail -5; fail=1
    fi
done < <(find "$SGF_SOURCE_DIR/tutorials" -path '*/system/*' -type f ! -name '*.py' -o -path '*/constant/*' -type f ! -path '*/polyMesh/*' | sort)
[ $n -gt 0 ] || { echo "no dictionaries found"; exit 1; }
echo "$n dictionaries checked"
exit $fail
