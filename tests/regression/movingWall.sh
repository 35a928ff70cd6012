#!/bin/bash
# A ghost wall that translates (velocity keyword): the coarse granularColumn2D with its left wall
# pushed to the right at 0.05 m/s for 0.1 s. Its particles move by exactly 5 mm, the other
# walls stay, and no soil particle is left behind the moving wall's plane.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase granularColumn2D)
trap 'rm -rf "$c"' EXIT
sed -i 's/^\( *left *{ type ghostParticles; slip freeSlip;\) }/\1 velocity (0.05 0 0); }/' "$c/constant/cloudProperties"
grep -q "velocity (0.05 0 0)" "$c/constant/cloudProperties" || { echo "could not set the wall velocity"; grep left "$c/constant/cloudProperties"; exit 1; }
prepareColumn "$c" 0.1 0.1
setEntry "$c/system/controlDict" writeFormat ascii
(cd "$c" && sphGeoFoam > log 2>&1) || { tail "$c/log"; exit 1; }
/usr/bin/python3 - "$c" <<'PY' || exit 1
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
case = sys.argv[1]
w0, w1 = sgfcase.read_cloud(case, '0', 'walls'), sgfcase.read_cloud(case, '0.1', 'walls')
i0 = np.argsort(w0['origId']); i1 = np.argsort(w1['origId'])
x0, x1 = w0['positions'][i0], w1['positions'][i1]
if len(x0) != len(x1):  # the gate (removed at 0) is not in the later folder
    keep = np.isin(np.sort(w0['origId']), np.sort(w1['origId']))
    x0 = x0[keep]
d = x1 - x0
moved = np.abs(d[:, 0] - 0.005) < 1e-9
still = np.abs(d).max(axis=1) < 1e-12
print('wall particles moved by 5 mm: %d, fixed: %d, other: %d' % (moved.sum(), still.sum(), len(d) - moved.sum() - still.sum()))
ok = moved.sum() > 0 and still.sum() > 0 and moved.sum() + still.sum() == len(d)
plane = x1[moved, 0].max() + 0.5 * 0.005  # the wall particles sit dx/2 behind the plane
soil = sgfcase.read_cloud(case, '0.1', 'soil')['positions']
print('moving wall plane at x = %.4f m, leftmost soil particle at %.4f m' % (plane, soil[:, 0].min()))
ok &= soil[:, 0].min() >= plane - 1e-9
sys.exit(0 if ok else 1)
PY
echo "moving wall checks passed"
