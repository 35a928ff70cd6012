#!/bin/bash
# Coarse rectangularColumn (Lube et al. 2005, a = 0.5): 3-D half channel with a symmetry plane
# at dx = 4 mm and 2-D at dx = 2 mm; the validation requires the run-out within 35 % of 14.4 cm.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase rectangularColumn)
trap 'rm -rf "$c"' EXIT
cd "$c"
for d in threeD twoD; do
    (cd $d && rm -rf [0-9]* log.* && setParticles > log.setParticles 2>&1 && sphGeoFoam > log.sphGeoFoam 2>&1) \
        || { tail -20 $d/log.*; exit 1; }
done
/usr/bin/python3 validation/validate.py
