#!/bin/bash
# The shakingColumn tutorial at dx = 1 m (one run of the whole 42 s Port Island record, a few
# seconds): the hard case stays stable, the energy balance closes within 1 %, and the regression
# guard of the surface PGA and of the first peak of the transfer function (frequency, height) holds;
# then the quiet-base variant (-quietBase -dx 1): the surface follows the outcrop record delayed by H/Vs.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase shakingColumn)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 1 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
grep -E "^1 |dx 1:|guard|overall" validation/result.txt
grep -q "overall: PASS" validation/result.txt || exit 1
# the quiet base that carries the record: the surface follows the outcrop motion
./Allrun -quietBase -dx 1 > log.quietBase 2>&1 || { cat log.quietBase; exit 1; }
grep -E "^1 |guard|overall" validation/result_quietBase.txt
grep -q "overall: PASS" validation/result_quietBase.txt
