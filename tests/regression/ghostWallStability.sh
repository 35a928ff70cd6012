#!/bin/bash
# Stability of ghost-particle walls with an elastic solid at rest (3-D). An elastic block fills a
# box of noSlip ghost walls; the base creeps sideways at 1e-9 m/s, the smallest disturbance there
# is. A stable discretisation leaves the block at rest: after 1.2 s its stresses are below 1 Pa
# (the base has moved 1.2 nm).
# The ghosts carry the soil particle's stress, so the momentum equation's wall term is
# 2 sigma_A . G_A / rho; its adjoint in the velocity gradient is the mirror velocity
# 2 vWall - vA (beta = 2). With `gradientVelocity mirror` (the default) the velocity gradient
# takes the mirror whatever betaMax is, and the block stays at rest at betaMax 1, 1.5 and 3.
# With `gradientVelocity extrapolated` (Zhu's beta in every sum) and betaMax 1 (vB = vWall) the two
# wall terms are not adjoint and the block's energy grows from nothing (measured: max |sigma|
# 260 Pa at 0.6 s and 38 kPa at 1.2 s; the growth does not depend on the time step). The test asks
# for the mirror runs to stay below 1 Pa and for the extrapolated betaMax 1 run to show the growth
# (above 100 Pa), so that the test sees what it guards against.
set -u
. "$(dirname "$0")/caseTools.bash"
blockRun() {  # blockRun BETAMAX GRADIENTVELOCITY CASE
    local c=$3
    mkdir -p "$c/system" "$c/constant"
    { foamHeader controlDict; cat <<'END'
application     sphGeoFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         1.2;
deltaT          1e-5;
adjustTimeStep  yes;
maxCo           0.3;
maxDeltaT       1e-3;
writeControl    adjustableRunTime;
writeInterval   0.6;
writeFormat     binary;
writePrecision  8;
maxSpeed        100;    // the growth of betaMax 1 is what the test measures: the run's guard
maxKineticEnergy 1e6;   // (10 times the base's creep, 1e-8 m/s, by default) would stop it
END
    } > "$c/system/controlDict"
    { foamHeader setParticlesDict; cat <<'END'
convertToMeters 1;
dimension       3;
dx              0.01;
particleSpacing $dx;
vertices ( (-0.08 -0.08 -0.03) (0.08 -0.08 -0.03) (0.08 0.08 -0.03) (-0.08 0.08 -0.03)
           (-0.08 -0.08 0.11)  (0.08 -0.08 0.11)  (0.08 0.08 0.11)  (-0.08 0.08 0.11) );
blocks ( hex (0 1 2 3 4 5 6 7) block (16 16 14) );
materials { block clay; }
density   { clay 1390; }
regions
(
    box { min (-0.05 -0.05 -1); max (0.05 0.05 1); invert yes; action wall container; }
    box { min (-1 -1 -1); max (1 1 0); action wall base; }
);
END
    } > "$c/system/setParticlesDict"
    { foamHeader cloudProperties; cat <<END
kernel               { type cubicSpline; }
smoothingLengthRatio 1.2;
integrator           { type leapFrog; }
artificialViscosity  { type monaghan; alpha 1.0; beta 0; }
gravity              (0 0 0);
materials { clay { type linearElastic; rho 1390; G 0.43e6; nu 0.45; } }
boundaries
{
    container { type ghostParticles; slip noSlip; betaMax $1; gradientVelocity $2; }
    base      { type ghostParticles; slip noSlip; betaMax $1; gradientVelocity $2; velocity (1e-9 0 0); }
}
END
    } > "$c/constant/cloudProperties"
    (cd "$c" && setParticles > log.setParticles 2>&1) || { tail "$c/log.setParticles"; return 1; }
    (cd "$c" && sphGeoFoam > log.sphGeoFoam 2>&1) || { tail "$c/log.sphGeoFoam"; return 1; }
}
root=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
blockRun 1 mirror "$root/mirror-beta1" || exit 1
blockRun 1.5 mirror "$root/mirror-beta1.5" || exit 1
blockRun 3 mirror "$root/mirror-beta3" || exit 1
blockRun 1 extrapolated "$root/extrapolated-beta1" || exit 1
grep -q "wall 'base': noSlip ghosts with betaMax 1 (< 1.5) and gradientVelocity extrapolated" \
    "$root/extrapolated-beta1/log.sphGeoFoam" || { echo "no warning for extrapolated betaMax 1"; exit 1; }
for c in mirror-beta1 mirror-beta1.5 mirror-beta3; do
    grep -q "Warning" "$root/$c/log.sphGeoFoam" && { echo "a warning for $c"; exit 1; }
done
/usr/bin/python3 - "$root"/mirror-beta1 "$root"/mirror-beta1.5 "$root"/mirror-beta3 "$root"/extrapolated-beta1 <<'PY' || exit 1
import os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
peak = []
for case in sys.argv[1:]:
    s = {t: np.abs(sgfcase.read_cloud(case, t)['sigma']).max() for t in ('0.6', '1.2')}
    peak.append(max(s.values()))
    print('%s: max |sigma| %.3g Pa at 0.6 s, %.3g Pa at 1.2 s' % (os.path.basename(case), s['0.6'], s['1.2']))
ok = max(peak[:3]) < 1.0 and peak[3] > 100.0
print('mirror at rest for betaMax 1, 1.5, 3 (< 1 Pa), extrapolated betaMax 1 grows (> 100 Pa): %s'
      % ('ok' if ok else 'FAIL'))
sys.exit(0 if ok else 1)
PY
echo "ghost wall stability checks passed"
