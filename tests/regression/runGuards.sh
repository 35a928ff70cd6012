#!/bin/bash
# The run's guards and checks (docs/reliability.md), each on the coarse column, each a few
# seconds: a diverging run stops with exit 1 naming time, particle and field and leaves the last
# good state as the latest time; a step that cannot end the run stops it at the start; a failed
# function-object write names its file; a killed run's temporaries are removed; bad or
# suspicious settings in cloudProperties give an error or a banner warning.
set -u
. "$(dirname "$0")/caseTools.bash"
root=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
fresh() {  # fresh NAME: a coarse column (1 cm) to 0.1 s, set up
    local c="$root/$1"
    mkdir -p "$c" && cp -r "$SGF_SOURCE_DIR/tutorials/granularColumn2D/." "$c/"
    (cd "$c" && rm -rf [0-9]* postProcessing log.* constant/polyMesh runs && echo "dx 10;" > system/resolution)
    setEntry "$c/system/controlDict" endTime 0.1
    setEntry "$c/system/controlDict" writeInterval 0.01
    echo "$c"
}
setup() { (cd "$1" && setParticles > log.setParticles 2>&1) || { cat "$1/log.setParticles"; exit 1; }; }
expectFailure() {  # expectFailure CASE TEXT...: sphGeoFoam exits 1 and its log has every TEXT
    local c=$1 rc; shift
    (cd "$c" && timeout 120 sphGeoFoam > log.sphGeoFoam 2>&1); rc=$?
    [ $rc = 1 ] || { echo "$(basename "$c"): exit code $rc, expected 1"; tail -5 "$c/log.sphGeoFoam"; exit 1; }
    for t in "$@"; do
        grep -qF -- "$t" "$c/log.sphGeoFoam" || { echo "$(basename "$c"): no '$t' in"; tail -8 "$c/log.sphGeoFoam"; exit 1; }
    done
    echo "$(basename "$c"): $(grep -A1 'FATAL' "$c/log.sphGeoFoam" | tail -1 | cut -c1-160)"
}
latest() { ls "$1" | grep -E '^[0-9.e+-]+$' | sort -g | tail -1; }

# 1. a fixed step 3.4 times the stable one diverges: stopped, the latest time is a good state
c=$(fresh fixedStep); setup "$c"
setEntry "$c/system/controlDict" adjustTimeStep no
setEntry "$c/system/controlDict" deltaT 6e-4
setEntry "$c/system/controlDict" writeInterval 0.004
expectFailure "$c" "the run has diverged" "particle " "This state is not written: the latest time folder"
t=$(latest "$c")
grep -qF "the latest time folder, $t, is the last good state" "$c/log.sphGeoFoam" || { echo "log does not name $t"; exit 1; }
/usr/bin/python3 - "$c" "$t" <<'PY' || exit 1
import sys, os, numpy as np
sys.path.insert(0, os.environ['SGF_SOURCE_DIR'] + '/etc/python')
import sgfcase
cloud = sgfcase.read_cloud(sys.argv[1], sys.argv[2])
for k in ('positions', 'U', 'sigma', 'rho'):
    assert np.all(np.isfinite(cloud[k])), k
speed = np.sqrt((np.asarray(cloud['U'])**2).sum(axis=1)).max()
assert speed < 5, speed  # a free fall over the column's 0.15 m is 1.7 m/s
print('latest time %s is finite, fastest particle %.2f m/s' % (sys.argv[2], speed))
PY

# 2. steps that could never reach endTime: stopped at the start, naming the limit and the particle
c=$(fresh tinyCourant); setup "$c"; setEntry "$c/system/controlDict" maxCo 1e-30
expectFailure "$c" "is below minDeltaT" "Courant limit" "wave speed c = "
c=$(fresh stiff); setup "$c"; sed -i 's/^\( *K  *\)0.7e6;/\11e300;/' "$c/constant/cloudProperties"
expectFailure "$c" "is below minDeltaT" "wave speed c = 2.469e+148 m/s"
c=$(fresh heavy); setup "$c"; sed -i "s/^gravity .*/gravity (0 -1e16 0);/" "$c/constant/cloudProperties"
expectFailure "$c" "is below minDeltaT" "force limit" "|dU/dt|"

# 3. a full disk under a function object's file: stopped, the file named
c=$(fresh fullDisk); setup "$c"
mkdir -p "$c/postProcessing/info/0" && ln -s /dev/full "$c/postProcessing/info/0/cloudInfo.dat"
expectFailure "$c" "cannot write ./postProcessing/info/0/cloudInfo.dat" "No space left on device"

# 4. a killed run's hidden temporaries are removed at the next start, a living one's are kept
c=$(fresh stale); setup "$c"
sleep 30 & alive=$!
dead=$(( $(cat /proc/sys/kernel/pid_max) - 1 )); while kill -0 $dead 2>/dev/null; do dead=$((dead - 1)); done
mkdir -p "$c/.0.01.tmp-$dead/lagrangian" "$c/.0.02.tmp-$alive" && touch "$c/constant/.cloudProperties.tmp-$dead-0"
setEntry "$c/system/controlDict" endTime 0.001
(cd "$c" && sphGeoFoam > log.sphGeoFoam 2>&1) || { tail "$c/log.sphGeoFoam"; exit 1; }
kill $alive
grep -q "Removed ./.0.01.tmp-$dead: left by a run that was killed" "$c/log.sphGeoFoam" || { echo "stale folder not reported"; exit 1; }
[ ! -e "$c/.0.01.tmp-$dead" ] && [ ! -e "$c/constant/.cloudProperties.tmp-$dead-0" ] || { echo "stale temporaries left"; exit 1; }
[ -d "$c/.0.02.tmp-$alive" ] || { echo "a living process's folder was removed"; exit 1; }
echo "stale: removed the dead writer's temporaries, kept the living one's"
# uniform/time names its folder with one pair of quotes (foamDictionary reads it as one word)
grep -q '^    location    "0.001/uniform";$' "$c/0.001/uniform/time" || { grep location "$c/0.001/uniform/time"; exit 1; }

# 5. settings: errors with file and line, or a banner warning where they may be meant
c=$(fresh noGravity); setup "$c"; sed -i '/^gravity/d' "$c/constant/cloudProperties"
expectFailure "$c" "keyword 'gravity' is missing"
c=$(fresh gravityG); setup "$c"; sed -i 's/^gravity /g /' "$c/constant/cloudProperties"
expectFailure "$c" "cloudProperties:18: unknown keyword 'g': it is no keyword here"
c=$(fresh endBeforeStart); setup "$c"; sed -i 's/^startFrom .*/startFrom startTime;/' "$c/system/controlDict"
setEntry "$c/system/controlDict" endTime -1
expectFailure "$c" "keyword 'endTime': endTime -1 is before the start time 0"
c=$(fresh density); setup "$c"; sed -i 's/^\( *rho  *\)2650;/\12000;/' "$c/constant/cloudProperties"
setEntry "$c/system/controlDict" endTime 0.001
(cd "$c" && sphGeoFoam > log.sphGeoFoam 2>&1) || { tail "$c/log.sphGeoFoam"; exit 1; }
grep -q "Warning: material 'bars': the particles carry rho 2650 kg/m^3 (setParticles) but cloudProperties says rho 2000" \
    "$c/log.sphGeoFoam" || { echo "no density warning"; grep -i warn "$c/log.sphGeoFoam"; exit 1; }
echo "density: warned"
echo "run guards and checks passed"
