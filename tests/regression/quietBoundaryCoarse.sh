#!/bin/bash
# The quietBoundary tutorial at dx = 40 mm (3 runs, a few seconds): the half-space under a surface
# impulse with quiet and rigid far boundaries and the large reference domain; its validation decides
# (quiet reflects less than rigid at MN2; the regression guard of the peaks and of the errors against
# the large domain and against Lamb's problem at this spacing), and lamb2d.py's own self-test (about 20 s).
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase quietBoundary)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 0.04 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
regressionValues log.Allrun
grep -E "guard|overall|reflects" validation/result.txt
grep -q "overall: PASS" validation/result.txt || exit 1
# the reference itself: Lamb's solution against an independent f-k integration, Flamant, scaling
/usr/bin/python3 validation/lamb2d.py --selftest > log.lamb 2>&1 || { cat log.lamb; exit 1; }
tail -1 log.lamb
