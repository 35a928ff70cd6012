#!/bin/bash
# The density floor (cloudProperties densityFloor, docs/theory.md §2). One soil particle sits in
# the corner of three noSlip ghost walls (3-D, dx 1 cm), a cohesionless Drucker-Prager sand that
# cannot hold tension, and gravity pulls it out of the corner,
# along (1 1 1). The continuity equation's wall terms m_B (v_A - v_B) . grad W are all it has:
# leaving the corner, it loses about 1.4 rho0 of density before it is out of the walls' reach
# (twice the walls' share of its kernel sum, 7/8 of 0.82 rho0). With the default floor (0.1) the
# run ends at 0.2 s, says when the floor is first reached, counts the held particle-steps in its
# summary, and the particle's density is 0.1 rho0 at the end. With `densityFloor 0` the run stops
# when the density reaches zero (the failure the floor is for: the rectangular column's lone particles,
# tutorials/rectangularColumn/README.md).
set -u
. "$(dirname "$0")/caseTools.bash"
cornerRun() {  # cornerRun FLOORLINE CASE
    local c=$2
    mkdir -p "$c/system" "$c/constant"
    { foamHeader controlDict; cat <<'END'
application     sphGeoFoam;
startFrom       latestTime;
startTime       0;
stopAt          endTime;
endTime         0.2;
deltaT          1e-4;
adjustTimeStep  yes;
maxCo           0.3;
maxDeltaT       1e-3;
writeControl    adjustableRunTime;
writeInterval   0.1;
writeFormat     ascii;
writePrecision  10;
END
    } > "$c/system/controlDict"
    { foamHeader setParticlesDict; cat <<'END'
convertToMeters 1;
dimension       3;
dx              0.01;
particleSpacing $dx;
vertices ( (-0.03 -0.03 -0.03) (0.05 -0.03 -0.03) (0.05 0.05 -0.03) (-0.03 0.05 -0.03)
           (-0.03 -0.03 0.05)  (0.05 -0.03 0.05)  (0.05 0.05 0.05)  (-0.03 0.05 0.05) );
blocks ( hex (0 1 2 3 4 5 6 7) block (8 8 8) );
materials { block sand; }
density   { sand 2000; }
regions
(
    box { min (-1 -1 -1); max (0 1 1); action wall walls; }
    box { min (-1 -1 -1); max (1 0 1); action wall walls; }
    box { min (-1 -1 -1); max (1 1 0); action wall walls; }
    box { min (0.01 -1 -1); max (1 1 1); action delete; }
    box { min (-1 0.01 -1); max (1 1 1); action delete; }
    box { min (-1 -1 0.01); max (1 1 1); action delete; }
);
END
    } > "$c/system/setParticlesDict"
    { foamHeader cloudProperties; cat <<END
kernel               { type cubicSpline; }
smoothingLengthRatio 1.2;
integrator           { type leapFrog; }
artificialViscosity  { type monaghan; alpha 0.1; beta 0; }
gravity              (5.664 5.664 5.664);
$1
materials { sand { type druckerPrager; rho 2000; G 1e5; nu 0.3; phi 30; c 0; } }
boundaries { walls { type ghostParticles; slip noSlip; } }
END
    } > "$c/constant/cloudProperties"
    (cd "$c" && setParticles > log.setParticles 2>&1) || { tail "$c/log.setParticles"; return 1; }
    (cd "$c" && sphGeoFoam > log.sphGeoFoam 2>&1)
}
root=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
fail=0
if ! cornerRun "" "$root/default"; then
    echo "FAIL: with the default floor the run stopped:"; tail -8 "$root/default/log.sphGeoFoam"; exit 1
fi
grep -q 'a particle reached the density floor (densityFloor 0.1' "$root/default/log.sphGeoFoam" \
    && echo "PASS: the first hold is reported" || { echo "FAIL: no line when the floor is first reached"; fail=1; }
held=$(sed -n 's/^Soil densities held at the floor (densityFloor 0.1 of rho0): \([0-9]*\) particle-steps$/\1/p' "$root/default/log.sphGeoFoam")
[ -n "$held" ] && [ "$held" -gt 0 ] && echo "PASS: the summary counts $held held particle-steps" \
    || { echo "FAIL: the summary has no count of held particle-steps"; fail=1; }
/usr/bin/python3 - "$root/default" <<'END' || fail=1
import os, sys
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
c = sgfcase.read_cloud(sys.argv[1], '0.2')
rho, x = c['rho'], c['positions']
ok = len(rho) == 1 and abs(rho[0] - 200.0) < 1e-6 * 200 and min(x[0]) > 0.03
print('%s: one particle (%d), its density %.6g kg/m^3 (the floor 200), at (%.3g %.3g %.3g) m, out of the walls\' reach'
      % ('PASS' if ok else 'FAIL', len(rho), rho[0], *x[0]))
sys.exit(0 if ok else 1)
END
cornerRun "densityFloor 0;" "$root/none" && { echo "FAIL: without the floor the run did not stop (the test no longer sees the failure)"; fail=1; }
grep -Eq 'rho = (-|0 kg)' "$root/none/log.sphGeoFoam" && echo "PASS: without the floor the density reaches zero and the run stops" \
    || { echo "FAIL: without the floor the run stopped for another reason:"; grep -A2 FATAL "$root/none/log.sphGeoFoam"; fail=1; }
exit $fail
