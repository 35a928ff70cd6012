#!/bin/bash
# The waveReflection tutorial at dx = 20 mm: P and S pulses on a quiet and a rigid base (4 runs), and
# P and S beams at 0, 30 and 60 degrees on a quiet bottom against a deeper reference box (-oblique,
# 12 runs, about 20 s). Its validation decides: the regression guards of the reflected fraction R (and
# the incident energy) at this spacing; a change in the quiet boundary, the surface loads or the SPH
# sums fails them.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase waveReflection)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 0.02 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
regressionValues log.Allrun
grep -E "guard|overall" validation/result.txt
grep -q "overall: PASS" validation/result.txt || exit 1
./Allrun -oblique -dx 0.02 > log.Allrun.oblique 2>&1 || { cat log.Allrun.oblique; exit 1; }
regressionValues log.Allrun.oblique
grep -E "regression|overall" validation/result_oblique.txt
grep -q "overall: PASS" validation/result_oblique.txt
