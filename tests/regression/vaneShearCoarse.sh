#!/bin/bash
# The vaneShear tutorial at dx = 1 cm, 0.4 rad/s, half a radian of rotation: rotating ghost blade
# made from a region, surface pressure on top, wallLoads torque -> Su. The peak Su within 10 % of
# 6.4 kPa (the case's peak cohesion is calibrated at 0.5 cm on Wartman's 5.02 kPa; 1 cm gives more), softening
# after the peak (Su at the end below 80 % of the peak), and the plastic strain in a band at the
# blade (80 % of it within 3.5 cm of the axis; the container is at 5 cm). The blade as drawn at 1 cm
# (arms to 1.5 + 0.5 cm, 5 cm high) turns Su into f = 0.3598 of itself (Eq. 3-62 with d = 4 cm).
set -u
. "$(dirname "$0")/caseTools.bash"
tutorialCase vaneShear
sed -i 's/^rotation .*/rotation     0.5;/' constant/loading
runCase
/usr/bin/python3 validation/validate.py --run coarse --omega 0.4 || exit 1
read -r name omega peak at end rband wall drawn < validation/result.txt
/usr/bin/python3 - "$peak" "$end" "$rband" "$drawn" <<'END'
import sys
peak, end, rband, drawn = (float(v) for v in sys.argv[1:])
ok = abs(peak / 6.4e3 - 1) < 0.10 and end < 0.8 * peak and rband < 0.035 and abs(drawn / 0.3598 - 1) < 0.005
print('peak Su %.2f kPa (6.4 +- 10 %%), end %.2f kPa (< 80 %% of the peak), band r80 %.2f cm (< 3.5), drawn-blade'
      ' factor %.4f (0.3598): %s' % (peak / 1e3, end / 1e3, 100 * rband, drawn, 'ok' if ok else 'FAIL'))
sys.exit(0 if ok else 1)
END
