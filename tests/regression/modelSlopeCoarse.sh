#!/bin/bash
# The modelSlope tutorial, coarse: dx 2 cm through the strong part of the record (12 s, about a minute
# on one thread). Its validation decides: the regression guard of potentiometer 11's displacement and
# accelerometer 7's spectral peak (validation/modelSlope.py GUARD); a 5 % change of the soft clay's
# strength fails it (README). The same with quiet side walls (-quietSides: its own guard, and the static
# free field holding the soil beside them before the shaking), and a restart in the middle of the shaking.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase modelSlope)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 0.02 -endTime 12 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
regressionValues log.Allrun
r=runs/viscoplastic-dx0.02/validation/result.txt
cat $r
grep -q "overall: PASS" $r || exit 1
./Allrun -quietSides -dx 0.02 -endTime 12 > log.Allrun.quiet 2>&1 || { cat log.Allrun.quiet; exit 1; }
regressionValues log.Allrun.quiet
cat runs/quietSides-dx0.02/validation/result.txt
grep -q "overall: PASS" runs/quietSides-dx0.02/validation/result.txt || exit 1
# a restart in the middle of the shaking (from the time 10 folder) gives the same potentiometer history
r=runs/viscoplastic-dx0.02
cp -r $r restart && rm -rf restart/1[1-9] restart/postProcessing restart/log.sphGeoFoam
(cd restart && sphGeoFoam > log.sphGeoFoam 2>&1) || { tail restart/log.sphGeoFoam; exit 1; }
/usr/bin/python3 - "$r/postProcessing/potentiometers/0/displacement" \
    "restart/postProcessing/potentiometers/10/displacement" <<'PY' || exit 1
import sys
sys.path.insert(0, __import__('os').environ['SGF_SOURCE_DIR'] + '/etc/python')
import numpy as np, sgfcase
t0, u0 = sgfcase.read_probe(sys.argv[1])
t1, u1 = sgfcase.read_probe(sys.argv[2])
keep = t0 > 10 + 1e-9
n = min(keep.sum(), len(t1))
dt, du = np.abs(t0[keep][:n] - t1[:n]).max(), np.abs(u0[keep][:n] - u1[:n]).max()
print('restart from 10 s: %d potentiometer rows compared, largest differences %.3g s, %.3g m' % (n, dt, du))
sys.exit(0 if n > 100 and dt <= 1e-9 and du <= 1e-12 else 1)
PY
