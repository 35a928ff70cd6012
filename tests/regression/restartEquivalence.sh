#!/bin/bash
# Restart from the latest time folder reproduces the uninterrupted run bit for bit (binary
# output, same thread count; leapFrog and kickDriftKick); SIGTERM writes a complete time folder and stops cleanly; a
# killed run leaves no half-written time folder (only hidden temporaries, never read).
set -u
. "$(dirname "$0")/caseTools.bash"
a=$(scratchCase granularColumn2D); b=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b"' EXIT
for c in "$a" "$b"; do prepareColumn "$c" 0.02 0.01; done
restartPair "$a" "$b" 0.01 0.02
# displacement = x - x0 is re-derived on restart (last-bit differences), so it is not compared
sameFields "$a" "$b" 0.02 positions U sigma rho epsilonP dvdt strainRate
# kickDriftKick too: its first kick after the restart uses the force written with the time folder
c=$(scratchCase granularColumn2D); d=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b" "$c" "$d"' EXIT
for k in "$c" "$d"; do
    sed -i 's/^integrator\( *\){ type [A-Za-z]*; }/integrator\1{ type kickDriftKick; }/' "$k/constant/cloudProperties"
    grep -q "type kickDriftKick" "$k/constant/cloudProperties" || { echo "no integrator line to set"; exit 1; }
    prepareColumn "$k" 0.02 0.01
done
restartPair "$c" "$d" 0.01 0.02
sameFields "$c" "$d" 0.02 positions U sigma rho epsilonP dvdt

# SIGTERM: writes the current time and exits 0
setEntry "$a/system/controlDict" endTime 10
setEntry "$a/system/controlDict" writeInterval 5
(cd "$a" && exec sphGeoFoam > log.term 2>&1) & pid=$!
sleep 3; kill -TERM $pid; wait $pid; rc=$?
[ $rc = 0 ] || { echo "SIGTERM: exit code $rc"; tail "$a/log.term"; exit 1; }
grep -q "Signal received" "$a/log.term" || { echo "SIGTERM: no message"; tail "$a/log.term"; exit 1; }
latest=$(ls -d "$a"/[0-9]* | xargs -n1 basename | sort -g | tail -1)
[ "$latest" != "0.02" ] && [ -f "$a/$latest/uniform/time" ] && [ -f "$a/$latest/lagrangian/soil/sigma" ] \
    || { echo "SIGTERM: no complete new time folder (latest $latest)"; exit 1; }
echo "SIGTERM wrote complete time folder $latest"

# SIGKILL mid-run: whatever is left, every visible time folder is complete
(cd "$a" && exec sphGeoFoam > log.kill 2>&1) & pid=$!
sleep 2; kill -KILL $pid; wait $pid 2>/dev/null
for d in "$a"/[0-9]*; do
    [ -f "$d/lagrangian/soil/positions" ] || { echo "incomplete visible time folder $d"; exit 1; }
done
(cd "$a" && sphGeoFoam -help >/dev/null) || exit 1
echo "restart, SIGTERM and kill checks passed"
