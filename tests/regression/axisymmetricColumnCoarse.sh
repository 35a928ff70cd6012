#!/bin/bash
# Coarse axisymmetricColumn (quarter domain, two symmetry planes): a = 0.5 and a = 3 at dx = 10 mm;
# the validation requires run-out within 50 % and final height within 35 % of the Lube (2004) fits.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase axisymmetricColumn)
trap 'rm -rf "$c"' EXIT
cd "$c"
./Allrun -a "0.5 3" || { tail -20 cases/*/log.* 2>/dev/null; exit 1; }
