#!/bin/bash
# Every dictionary shipped in tutorials/ is read by Debian's real foamDictionary (-expand),
# so users' OpenFOAM tools accept our files. Generated cases (runs/, cases/) are not checked; a
# fragment that a dictionary of its folder #includes (bladeDrawings) may use the includer's
# variables, and is then read through that dictionary, as OpenFOAM reads it. Data files beside
# them (records and tables: *.txt, *.csv, *.dat, *.AT2; notes: *.md) are not dictionaries.
set -u
command -v foamDictionary >/dev/null || { echo "SKIP: foamDictionary not installed (apt-get install openfoam)"; exit 77; }
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
fail=0; n=0
while IFS= read -r f; do
    n=$((n + 1))
    # from the case folder, as a user runs it ($FOAM_CASE is the case)
    d=$(dirname "$f")
    if out=$(cd "$(dirname "$d")" && foamDictionary -expand "$(basename "$d")/$(basename "$f")" 2>&1 >/dev/null); then
        echo "ok   ${f#$SGF_SOURCE_DIR/}"
    elif grep -lqs "^ *#include *\"$(basename "$f")\"" "$d"/*; then
        echo "ok   ${f#$SGF_SOURCE_DIR/} (a fragment: read through the dictionary that includes it)"
    else
        echo "FAIL ${f#$SGF_SOURCE_DIR/}"; echo "$out" | tail -5; fail=1
    fi
done < <(find "$SGF_SOURCE_DIR/tutorials" \( -path '*/runs/*' -o -path '*/cases/*' \) -prune -o \
              \( -path '*/system/*' -type f ! -name '*.py' -o -path '*/constant/*' -type f ! -path '*/polyMesh/*' \) \
              ! -name '*.md' ! -name '*.txt' ! -name '*.csv' ! -name '*.dat' ! -name '*.AT2' -print | sort)
[ $n -gt 0 ] || { echo "no dictionaries found"; exit 1; }
echo "$n dictionaries checked"
exit $fail
