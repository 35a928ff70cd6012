#!/bin/bash
# A rigid disc turning slowly in an elastic annulus (plane strain): the exact check of a rotating
# wall filled at its own spacing (setParticles `spacing`) and of the wallLoads torque. A disc of
# radius a turned by theta inside a fixed ring of radius b (no slip at both) shears the annulus
# with u_theta = A r + B / r; the torque per unit length on the disc is
#     T = 4 pi G theta / (1/a^2 - 1/b^2)
# (a pure shear: no volume change, so K plays no part). a = 0.1 m, b = 0.2 m, G = 1 MPa, the disc
# at 0.1 rad/s reached over 0.02 s; the shear wave crosses the annulus in 3 ms, so the response is
# quasi-static. T / theta is averaged over theta = 0.001 ... 0.003 rad.
# setParticles gives the region walls the normal and distance of their surface. The ghosts take
# the mirror velocity in the velocity gradient (gradientVelocity mirror, docs/theory.md §8.1) and
# Zhu's extrapolation (betaMax 1.5) in the viscosity. Measured: -8.8 % at dx = 5 mm, -4.1 % at
# 2.5 mm (with Zhu's velocity also in the gradient, `gradientVelocity extrapolated`: -15.6 % and
# -7.1 %; with that and betaMax 1, the ghosts taking the wall's velocity: -20.5 % and -13.8 %; a
# layer about h thick lags behind each wall). The test asks for errors within 12 % at 5 mm and 6 %
# at 2.5 mm, the second at most 0.6 times the first (the error shrinks with the spacing): above the
# mirror's error, below the extrapolated formulation's, so a return to it fails the test.
set -u
. "$(dirname "$0")/caseTools.bash"
discRun() {  # discRun DX CASE: prepare and run the disc at spacing DX [m] in CASE
    local c=$2
    mkdir -p "$c/system" "$c/constant"
    echo "dx $1;" > "$c/system/resolution"
    { foamHeader controlDict; cat <<'END'
application     sphGeoFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         0.04;
deltaT          1e-5;
adjustTimeStep  yes;
maxCo           0.3;
maxDeltaT       1e-3;
writeControl    adjustableRunTime;
writeInterval   0.04;
writeFormat     binary;
writePrecision  8;
functions
{
    disc { type wallLoads; walls (disc); origin (0 0 0); axis (0 0 1); executeInterval 10; }
}
END
    } > "$c/system/controlDict"
    { foamHeader setParticlesDict; cat <<'END'
convertToMeters 1;
dimension       2;
#include        "resolution"
Rc              #eval{ 0.2 + 3*$dx };   // outside of the ring: 3 layers beyond b = 0.2
n               #eval{ round(2*$Rc/$dx) };
particleSpacing $dx;
vertices ( (#eval{-$Rc} #eval{-$Rc} 0) ($Rc #eval{-$Rc} 0) ($Rc $Rc 0) (#eval{-$Rc} $Rc 0)
           (#eval{-$Rc} #eval{-$Rc} 1) ($Rc #eval{-$Rc} 1) ($Rc $Rc 1) (#eval{-$Rc} $Rc 1) );
blocks ( hex (0 1 2 3 4 5 6 7) annulus ($n $n 1) );
materials { annulus rubber; }
density   { rubber 1000; }
regions
(
    cylinder { p1 (0 0 -1); p2 (0 0 1); radius $Rc; invert yes; action delete; }
    cylinder { p1 (0 0 -1); p2 (0 0 1); radius 0.2; invert yes; action wall ring; }
    cylinder { p1 (0 0 -1); p2 (0 0 1); radius 0.1; action wall disc; spacing #eval{ 0.5*$dx }; }
);
END
    } > "$c/system/setParticlesDict"
    { foamHeader cloudProperties; cat <<'END'
kernel               { type cubicSpline; }
smoothingLengthRatio 1.2;
integrator           { type leapFrog; }
artificialViscosity  { type monaghan; alpha 0.5; beta 0; }
gravity              (0 0 0);
materials { rubber { type linearElastic; rho 1000; E 2.6e6; nu 0.3; } }   // G = 1 MPa
boundaries
{
    ring { type ghostParticles; slip noSlip; betaMax 1.5; }
    disc { type ghostParticles; slip noSlip; betaMax 1.5;
           rotation { origin (0 0 0); axis (0 0 1); omega 0.1; rampTime 0.02; } }
}
END
    } > "$c/constant/cloudProperties"
    (cd "$c" && setParticles > log.setParticles 2>&1) || { tail "$c/log.setParticles"; return 1; }
    grep -q "wall disc filled at spacing" "$c/log.setParticles" || { echo "the disc was not filled at its own spacing"; return 1; }
    (cd "$c" && sphGeoFoam > log.sphGeoFoam 2>&1) || { tail "$c/log.sphGeoFoam"; return 1; }
}
root=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
discRun 0.005 "$root/dx5" || exit 1
discRun 0.0025 "$root/dx2.5" || exit 1
/usr/bin/python3 - "$root/dx5" "$root/dx2.5" <<'PY' || exit 1
import math, os, sys
import numpy as np
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
a, b, G, omega, ramp = 0.1, 0.2, 1e6, 0.1, 0.02
exact = 4 * math.pi * G / (1 / a**2 - 1 / b**2)
err = []
for case, dx in zip(sys.argv[1:], ('5 mm', '2.5 mm')):
    d = sgfcase.read_dat(os.path.join(case, 'postProcessing/disc/0/wallLoads.dat'))
    t, Tz = d[:, 0], d[:, 6]
    theta = np.where(t < ramp, 0.5 * omega * t * t / ramp, omega * (t - 0.5 * ramp))
    sel = (theta >= 0.001) & (theta <= 0.003)
    k = np.mean(-Tz[sel] / theta[sel])   # the annulus turns the disc back: T_z < 0
    err.append(k / exact - 1)
    print('dx %s: T/theta %.4g N m per rad and m, exact 4 pi G / (1/a^2 - 1/b^2) = %.4g: %+.1f %%'
          % (dx, k, exact, 100 * err[-1]))
ok = abs(err[0]) < 0.12 and abs(err[1]) < 0.06 and abs(err[1]) <= 0.6 * abs(err[0])
print('within 12 %% at 5 mm and 6 %% at 2.5 mm, the second smaller (x %.2f): %s' % (abs(err[1]) / abs(err[0]), 'ok' if ok else 'FAIL'))
sys.exit(0 if ok else 1)
PY
echo "rotating disc torque checks passed"
