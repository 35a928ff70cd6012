#!/bin/bash
# The mkzCurves tutorial's SPH simple-shear sample (periodic in x, sheared by a moving ghost wall),
# coarse: dx = 1 cm (5 rows), amplitudes 1e-3 and 0.1. Its G/Gmax and damping must agree with the
# material-point driver on the same clay (validation/simpleShear.py decides: 1 % on G/Gmax, 2 % or
# 0.1 points on damping; measured: within 0.1 %).
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase mkzCurves)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allrun -dx 0.01 -a "1e-3 1e-1" > log.Allrun 2>&1
rc=$?
cat log.Allrun | grep -v '^Running'
exit $rc
