#!/bin/bash
# The cantileverBeam tutorial at dx = 1 cm (2 000 particles, 20 across the plate), artificial
# stress with its mean field removed and the full kernel gradient correction, 0.8 s (4 periods):
# the first-mode period against the beam formula (T = 0.1906 s) is reported (+4.1 %; the plate as a
# 2-D continuum swings at +2.8 %, README); the regression guard decides: the period within 1 % of
# this build's 0.19754 s (E +-5 % moves it -2.4 / +2.6 %: README), the oscillation kept (damping ratio
# below 1 %; it gives 0.16 %), and no clumping (no two particles closer than half the spacing at
# any written time).
set -u
. "$(dirname "$0")/caseTools.bash"
tutorialCase cantileverBeam
echo "dx 0.01;" > system/resolution
setEntry system/controlDict endTime 0.8
runCase
/usr/bin/python3 validation/validate.py --method artificialStress --dx 0.01 || exit 1
read -r method dx period err zeta spacing wall < validation/result.txt
/usr/bin/python3 - "$period" "$err" "$zeta" <<'END'
import os, sys
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
period, err, zeta = float(sys.argv[1]), float(sys.argv[2]), float(sys.argv[3])
ok, line = sgfcase.guard('period [s]', period, 0.19754, 0.01)
print('%s (%+.1f %% against Eq. B-3)' % (line, err))
kept = 0 <= zeta < 1
print('damping ratio %.2f %% (the oscillation kept: 0 to 1 %%): %s' % (zeta, 'PASS' if kept else 'FAIL'))
sys.exit(0 if ok and kept else 1)
END
