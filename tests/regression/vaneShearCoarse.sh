#!/bin/bash
# The vaneShear tutorial at dx = 1 cm, 0.4 rad/s, half a radian of rotation: rotating ghost blade
# made from a region, surface pressure on top, wallLoads torque -> Su. As in the tutorial's Allrun,
# validate.py --set-blade writes the blade as drawn into wallLoads (at 1 cm its arms reach
# 1.5 + 0.5 cm and it is 5 cm high: Su is f = 0.3598 of Eq. 3-62 with the real 2.5 x 5 cm blade).
# A regression guard, not a validation (the error against Wartman's 5.02 kPa, -26 % at this
# spacing, is the tutorial README's): the peak Su and the Su at the end (0.5 rad) within 2 % of this
# build's 3455 and 2348 Pa. c_f 5 % higher or lower moves them by +4.5 / +7.9 % and -4.7 / -7.9 %
# (measured: cPeak 3.7065e3 and 3.3535e3 in constant/loading), so either fails. Also softening after the
# peak (Su at the end below 80 % of the peak), the plastic strain in a band at the blade (80 % of it within 3.5 cm of the axis: 2.55 cm
# measured; the container is at 5 cm, and strain spread evenly over it would put 80 % within
# 4.47 cm; with betaMax 1 the walls' noise yielded the clay at the container, 3.5 cm), and
# wallLoads.dat's own Su equal to the drawn-blade Su validate.py reports.
set -u
. "$(dirname "$0")/caseTools.bash"
tutorialCase vaneShear
sed -i 's/^rotation .*/rotation     0.5;/' constant/loading
setParticles > log.setParticles 2>&1 || { cat log.setParticles; exit 1; }
/usr/bin/python3 validation/validate.py --set-blade || exit 1
grep -q 'vane *{ diameter 0.04; height 0.05; }' system/controlDict || { echo "--set-blade did not write d = 4 cm"; exit 1; }
sphGeoFoam > log.sphGeoFoam 2>&1 || { tail -20 log.sphGeoFoam; exit 1; }
/usr/bin/python3 validation/validate.py --run coarse --omega 0.4 || exit 1
read -r name omega peak at end rband wall drawn < validation/result.txt
/usr/bin/python3 - "$peak" "$end" "$rband" "$drawn" <<'END'
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
peak, end, rband, drawn = (float(v) for v in sys.argv[1:])
own = np.loadtxt('postProcessing/vane/0/wallLoads.dat')[:, 10].max()   # wallLoads' Su, the drawn blade
checks = [sgfcase.guard('peak Su [Pa]', peak, 3455, 0.02), sgfcase.guard('Su at 0.5 rad [Pa]', end, 2348, 0.02),
          sgfcase.guard('drawn-blade factor', drawn, 0.3598, 0.005),
          sgfcase.guard('wallLoads.dat Su / validate.py Su', own / peak, 1.0, 1e-3),
          (end < 0.8 * peak, 'softening: Su at the end %.4g kPa < 80 %% of the peak: %s'
           % (end / 1e3, 'PASS' if end < 0.8 * peak else 'FAIL')),
          (rband < 0.035, 'band: 80 %% of the plastic strain within r = %.2f cm (< 3.5): %s'
           % (100 * rband, 'PASS' if rband < 0.035 else 'FAIL'))]
for ok, line in checks:
    print(line)
sys.exit(0 if all(ok for ok, _ in checks) else 1)
END
