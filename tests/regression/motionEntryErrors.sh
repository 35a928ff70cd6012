#!/bin/bash
# A malformed motion entry of a shaking wall (RecordMotion.H) is an error naming the file, line and
# keyword, with what was expected, and changes nothing: sphGeoFoam exits 1 before it writes a time
# folder or postProcessing. Cases: a missing record, a zero direction, a low-pass above Nyquist, a
# misspelt keyword, a sweep's keyword in a record, a bad type.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase shakingColumn)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
setEntry system/column dx 1
setParticles > log.setParticles 2>&1 || { cat log.setParticles; exit 1; }
cp constant/base base.good   # the base's entry (constant/cloudProperties includes it)
before=$(find . -path ./log.sphGeoFoam -prune -o -print | sort)
fail=0
try() {  # try SED-EXPRESSION "EXPECTED TEXT"
    cp base.good constant/base
    sed -i "$1" constant/base
    if sphGeoFoam > log.sphGeoFoam 2>&1; then echo "FAIL: accepted ($1)"; fail=1; return; fi
    grep -q "constant/base:[0-9]*" log.sphGeoFoam && grep -qF -- "$2" log.sphGeoFoam ||
        { echo "FAIL: no file:line or no '$2' for ($1):"; cat log.sphGeoFoam; fail=1; return; }
    echo "refused ($1): $(grep -A1 'FATAL' log.sphGeoFoam | tail -1)"
    after=$(find . -path ./log.sphGeoFoam -prune -o -print | sort)
    [ "$before" = "$after" ] || { echo "FAIL: files changed after ($1):"; diff <(echo "$before") <(echo "$after"); fail=1; }
}
try 's|RSN1114_KOBE_H1.txt|nothere.txt|' "cannot open"
try 's|direction   (1 0 0);|direction   (0 0 0);|' "direction is zero"
try 's|lowpass 25;|lowpass 60;|' "Nyquist"
try 's|deltaT      0.01;|deltaTT     0.01;|' "deltaTT"
try 's|units       g;|units g; duration 3;|' "belongs to a sineSweep"
try 's|type        record;|type        recording;|' "record"
exit $fail
