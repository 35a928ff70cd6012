#!/bin/bash
# The shakingColumn tutorial at dx = 1 m (one run of the whole 42 s Port Island record, a few
# seconds): the hard case stays stable, the energy balance closes within 1 %, and the regression
# guard of the surface PGA and of the first peak of the transfer function (frequency, height) holds;
# then the quiet-base variant (-quietBase -dx 1): the surface follows the outcrop record delayed by H/Vs;
# the sine sweep (-sineSweep -dx 1): its first peak within 4 % of Vs/4H;
# and probeHistories relativeTo base matches the live relative probe at the written times.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase shakingColumn)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 1 > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
regressionValues log.Allrun
grep -E "^1 |dx 1:|guard|overall" validation/result.txt
grep -q "overall: PASS" validation/result.txt || exit 1
# the quiet base that carries the record: the surface follows the outcrop motion
./Allrun -quietBase -dx 1 > log.quietBase 2>&1 || { cat log.quietBase; exit 1; }
grep -E "^1 |guard|overall" validation/result_quietBase.txt
grep -q "overall: PASS" validation/result_quietBase.txt
# the sine sweep: the transfer function's first peak against Vs/4H (within validate.py's SWEEP_F1_TOL)
./Allrun -sineSweep -dx 1 > log.sineSweep 2>&1 || { cat log.sineSweep; exit 1; }
grep -E "sweep f1|overall" validation/result_sineSweep.txt
grep -q "overall: PASS" validation/result_sineSweep.txt || exit 1
# probeHistories relativeTo base (the written times) against the live relative probe
/usr/bin/python3 - <<'END' || exit 1
import sys
import os; sys.path.insert(0, os.path.join(os.environ['SGF_PROJECT_DIR'], 'etc', 'python'))
import numpy as np, sgfcase
run = 'runs/rigid-dx1'
t, v = sgfcase.read_probe(run + '/postProcessing/relative/0/displacement')
th, vh = sgfcase.read_probe(run + '/postProcessing/probeHistories/0/displacement')
err = max(abs(vh[k, 0, 0] - v[np.argmin(abs(t - tt)), 0, 0]) for k, tt in enumerate(th) if tt > 0)
print('probeHistories relativeTo base against the live probe at %d written times: largest difference %.2e m' % (len(th) - 1, err))
sys.exit(0 if err < 1e-9 else 1)
END
