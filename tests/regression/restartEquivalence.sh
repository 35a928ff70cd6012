#!/bin/bash
# Restart from the latest time folder reproduces the uninterrupted run bit for bit (binary
# output, same thread count); SIGTERM writes a complete time folder and stops cleanly; a
# killed run leaves no half-written time folder (only hidden temporaries, never read).
set -u
. "$(dirname "$0")/caseTools.bash"
a=$(scratchCase granularColumn2D); b=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b"' EXIT
for c in "$a" "$b"; do prepareColumn "$c" 0.02 0.01; done
(cd "$a" && sphGeoFoam > log.1 2>&1) || { echo "run A failed"; tail "$a/log.1"; exit 1; }
setEntry "$b/system/controlDict" endTime 0.01
(cd "$b" && sphGeoFoam > log.1 2>&1) || { echo "run B1 failed"; tail "$b/log.1"; exit 1; }
setEntry "$b/system/controlDict" endTime 0.02
(cd "$b" && sphGeoFoam > log.2 2>&1) || { echo "run B2 failed"; tail "$b/log.2"; exit 1; }
grep -q "starting from 0.01" "$b/log.2" || { echo "restart did not start from 0.01"; head -20 "$b/log.2"; exit 1; }
fail=0
for f in positions U sigma rho epsilonP dvdt strainRate; do  # displacement = x - x0 is re-derived on restart (last-bit differences)
    if cmp -s "$a/0.02/lagrangian/soil/$f" "$b/0.02/lagrangian/soil/$f"; then
        echo "identical: 0.02/lagrangian/soil/$f"
    else
        echo "DIFFERENT: 0.02/lagrangian/soil/$f"; fail=1
    fi
done
[ $fail = 0 ] || exit 1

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
