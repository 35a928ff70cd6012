#!/bin/bash
# runTimeModifiable: editing controlDict during the run takes effect (a new endTime ends it early).
set -u
. "$(dirname "$0")/caseTools.bash"
columnCase 5
setEntry system/controlDict endTime 100
setEntry system/controlDict writeInterval 50
setParticles > log.setParticles 2>&1 || exit 1
sphGeoFoam > log.sphGeoFoam 2>&1 & pid=$!
sleep 3
setEntry system/controlDict endTime 0.002
for i in $(seq 1 60); do kill -0 $pid 2>/dev/null || break; sleep 1; done
if kill -0 $pid 2>/dev/null; then kill -KILL $pid; echo "run did not stop after endTime was lowered"; exit 1; fi
wait $pid || { tail log.sphGeoFoam; exit 1; }
grep -q "Re-read" log.sphGeoFoam || { echo "no re-read message"; tail log.sphGeoFoam; exit 1; }
echo "endTime change took effect: $(grep Re-read log.sphGeoFoam | head -1)"

# stopAt writeNow during a run: writes the current time and stops
setEntry system/controlDict endTime 100
setEntry system/controlDict stopAt endTime
sphGeoFoam > log.sphGeoFoam2 2>&1 & pid=$!
sleep 3
before=$(ls -d [0-9]* | wc -l)
setEntry system/controlDict stopAt writeNow
for i in $(seq 1 60); do kill -0 $pid 2>/dev/null || break; sleep 1; done
if kill -0 $pid 2>/dev/null; then kill -KILL $pid; echo "stopAt writeNow did not stop the run"; exit 1; fi
wait $pid || { tail log.sphGeoFoam2; exit 1; }
after=$(ls -d [0-9]* | wc -l)
[ "$after" -gt "$before" ] || { echo "stopAt writeNow wrote no time folder"; tail log.sphGeoFoam2; exit 1; }
echo "stopAt writeNow took effect: wrote $(ls -d [0-9]* | sort -g | tail -1)"
