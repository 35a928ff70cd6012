#!/bin/bash
# Dictionary fuzzing, the bounded CI run (issue 14): tests/fuzz/fuzz.py mutates the shipped
# dictionaries and runs setParticles + sphGeoFoam (or soilElementTest) on each; a crash (signal),
# a hang, a runaway allocation or a non-zero exit without a message fails this test and prints the
# reproducer of each (a folder with the case, the diff, the logs and reproduce.sh). First the
# pinned trials (the failures of issue 14: deep nesting, deep #eval, maxCo 0, deltaT and maxDeltaT
# 1e-300, dx 1e-9, #include "/dev/zero", a self-include), then 80 random ones of a fixed seed: the
# same mutations every run. About a minute on 2 cores; a longer run by hand: tests/fuzz/README.md.
set -u
. "$(dirname "$0")/caseTools.bash"
command -v soilElementTest >/dev/null || echo "note: soilElementTest is not built; its seeds are skipped"
py=/usr/bin/python3
[ -x $py ] || { echo "SKIP: no $py"; exit 77; }
out=$(mktemp -d /tmp/sgf-fuzz-ci.XXXXXX)
keep=0
trap '[ $keep = 1 ] || rm -rf "$out"' EXIT
# --time-limit is a safety net (a loaded machine): the run stops starting trials after it
$py "$SGF_SOURCE_DIR/tests/fuzz/fuzz.py" --pinned --seed 14 --trials 80 --time-limit 70 --timeout 5 \
    --confirm-factor 3 --out "$out" --quiet
rc=$?
case $rc in
    0) echo "fuzzDictionaries: no crash, hang, runaway allocation or silent failure" ;;
    77) echo "SKIP: the applications are not built"; exit 77 ;;
    *) keep=1
       echo "fuzzDictionaries: FAILED; the reproducers are kept under $out/failures:"
       for f in "$out"/failures/*/info.txt; do [ -f "$f" ] && { echo; cat "$f"; }; done
       exit 1 ;;
esac
