#!/bin/bash
# Coarse variant of the flagship tutorial (dx = 5 mm, 800 particles): the validation step
# must pass (run-out within its stated tolerance of the reference, an undisturbed zone at the
# initial height).
set -u
. "$(dirname "$0")/caseTools.bash"
columnCase 5
setEntry system/controlDict endTime 0.7
setParticles > log.setParticles 2>&1 || { cat log.setParticles; exit 1; }
sphGeoFoam > log.sphGeoFoam 2>&1 || { tail -30 log.sphGeoFoam; exit 1; }
grep -q "^End" log.sphGeoFoam || { echo "solver did not finish"; exit 1; }
/usr/bin/python3 validation/validate.py --dx 5
