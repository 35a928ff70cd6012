#!/bin/bash
# Every drawing of the vane's blade builds (tutorials/vaneShear: Allrun -blade rows|real|cylinder
# uncomments one drawing in system/setParticlesDict, as done here): setParticles at dx = 1 cm with
# each, and the blade's wall particles counted (rows: four rows of the 1 cm lattice; real and
# cylinder: filled at 0.2 cm). A drawing's sizes that the chosen drawing leaves unused must not be
# an error (they live in the included system/bladeDrawings); 2026-12-18 the real and cylinder drawings
# failed on the rows' half thickness, unused, and Allrun -edges (the real blade drawn to 1.2 cm,
# the last case here) on the blade's radius, unused.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase vaneShear)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
echo 'dx 0.01;' > system/resolution
fail=0
for spec in "rows 60" "real 2100" "cylinder 3425" "real 2000 0.012"; do
    set -- $spec
    # Allrun -edges: the real blade drawn to another radius (a number for RbReal, so nothing uses Rb)
    [ -n "${3:-}" ] && sed -i "s/^RbReal .*/RbReal          $3;/" system/bladeDrawings
    sed -i "s|^    \(.*// blade [a-z]*\)$|//  \1|; s|^//  \(.*// blade $1\)$|    \1|" system/setParticlesDict
    [ "$(grep -c "^    .*// blade $1\$" system/setParticlesDict)" -ge 1 ] || { echo "FAIL: no line drawn '$1'"; fail=1; continue; }
    rm -rf constant/polyMesh [0-9]*
    if ! setParticles > log.setParticles 2>&1; then
        echo "FAIL: setParticles with the $1 blade:"; tail -5 log.setParticles; fail=1; continue
    fi
    n=$(awk '$1 == "wall" && $2 == "'"'blade':"'" { print $3 }' log.setParticles)
    if [ "$n" = "$2" ]; then echo "PASS: $1 blade${3:+ drawn to $3 m}, $n particles"; else echo "FAIL: $1 blade${3:+ drawn to $3 m}, '$n' particles, expected $2"; fail=1; fi
done
exit $fail
