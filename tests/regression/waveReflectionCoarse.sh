#!/bin/bash
# The waveReflection tutorial at dx = 20 mm (4 runs, seconds): P and S pulses on a quiet and a rigid
# base; its validation decides (the regression guard of the reflected fraction R and the incident
# energy at this spacing: a change in the quiet boundary, the surface loads or the SPH sums fails it).
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase waveReflection)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 0.02 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
grep -E "guard|overall" validation/result.txt
grep -q "overall: PASS" validation/result.txt
