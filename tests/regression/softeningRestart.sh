#!/bin/bash
# A strain-softening Drucker-Prager column with MKZ cyclic nonlinearity (granularColumn2D with a
# cohesion that softens from 400 Pa to 100 Pa, mkz a 1.1 b 0.65 d 1.5): the models run in the
# solver, epsilonP grows, and a restart from the middle reproduces the uninterrupted run bit for
# bit (epsilonP and the MKZ strain, reversal point and branch are the models' state).
set -u
. "$(dirname "$0")/caseTools.bash"
a=$(scratchCase granularColumn2D); b=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b"' EXIT
for c in "$a" "$b"; do
    sed -i 's/^ *c  *0;/        softening { type linear; cPeak 400; Hp -2e4; cResidual 100; } mkz { a 1.1; b 0.65; d 1.5; }/' "$c/constant/cloudProperties"
    grep -q "softening { type linear" "$c/constant/cloudProperties" || { echo "could not set the softening law"; exit 1; }
    prepareColumn "$c" 0.04 0.02
done
restartPair "$a" "$b" 0.02 0.04
sameFields "$a" "$b" 0.04 positions U sigma rho epsilonP mkzStrain mkzReversal mkzBranch
/usr/bin/python3 - "$a" <<'PY' || exit 1
import sys
import os
sys.path.insert(0, os.path.join(os.environ['SGF_SOURCE_DIR'], 'etc', 'python'))
import sgfcase
d = sgfcase.read_cloud(sys.argv[1], '0.04', 'soil')
e = d['epsilonP']
print('epsilonP: max %.3g, %d of %d particles yielded' % (e.max(), (e > 0).sum(), len(e)))
sys.exit(0 if e.max() > 1e-4 else 1)
PY
echo "softening run and restart checks passed"
