#!/bin/bash
# The same case on 1 and on 2 threads gives the same state bit for bit: every pair sum is
# gathered per particle in candidate order, and the constitutive update, kick and drift are per
# particle, so neither the thread ranges nor their balancing (the pair loop's and the constitutive
# update's, both moved by measured times) may change a result. The coarse granularColumn2D over
# 0.1 s: Drucker-Prager yielding behind a removed gate, ghost walls, ~40 balancing rounds.
set -u
. "$(dirname "$0")/caseTools.bash"
a=$(scratchCase granularColumn2D); b=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b"' EXIT
for c in "$a" "$b"; do prepareColumn "$c" 0.1 0.1; done
(cd "$a" && OMP_NUM_THREADS=1 sphGeoFoam > log.1 2>&1) || { echo "1 thread failed"; tail "$a/log.1"; exit 1; }
(cd "$b" && OMP_NUM_THREADS=2 sphGeoFoam > log.1 2>&1) || { echo "2 threads failed"; tail "$b/log.1"; exit 1; }
grep -q "Threads *: 2" "$b/log.1" || { echo "the second run did not use 2 threads"; head -12 "$b/log.1"; exit 1; }
grep -h "busy per thread" "$b/log.1"
sameFields "$a" "$b" 0.1 positions U sigma rho epsilonP dvdt strainRate displacement
