#!/bin/bash
# A run stopped at any write time and restarted reproduces the straight run bit for bit: at 1, 2
# and 3 times writeInterval (3 x 0.01 is not the double 0.03: the step before it was computed
# from a different target in the stopped run, before write times were counted, Time.H), in
# binary, in ascii at writePrecision 17, and from the HDF5 file.
set -u
. "$(dirname "$0")/caseTools.bash"
root=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$root"' EXIT
fields="positions U sigma rho epsilonP dvdt strainRate"
make() {  # make NAME FORMAT: a coarse column to 0.04, writing every 0.01
    local c="$root/$1"
    mkdir -p "$c" && cp -r "$SGF_SOURCE_DIR/tutorials/granularColumn2D/." "$c/"
    (cd "$c" && rm -rf [0-9]* postProcessing log.* constant/polyMesh runs)
    prepareColumn "$c" 0.04 0.01
    case $2 in
        ascii) setEntry "$c/system/controlDict" writeFormat ascii; setEntry "$c/system/controlDict" writePrecision 17 ;;
        hdf5)  sed -i 's/^writeFormat .*/&\noutputFormat both;/' "$c/system/controlDict" ;;
    esac
    echo "$c"
}
run() { (cd "$1" && sphGeoFoam > "log.$2" 2>&1) || { echo "run $1 ($2) failed"; tail "$1/log.$2"; exit 1; }; }

for fmt in binary ascii hdf5; do
    a=$(make straight-$fmt $fmt) || exit 1
    run "$a" 1
    ks="1 2 3"; [ $fmt = binary ] || ks=3
    for k in $ks; do
        b=$(make stop$k-$fmt $fmt) || exit 1
        tmid=$(/usr/bin/python3 -c "print(0.01 * $k)")
        setEntry "$b/system/controlDict" endTime "$tmid"
        run "$b" 1
        setEntry "$b/system/controlDict" endTime 0.04
        [ $fmt = hdf5 ] && rm -rf "$b/$(ls "$b" | grep -E '^0\.0[1-9]$' | sort -g | tail -1)/lagrangian"  # from the .h5
        run "$b" 2
        grep -q "starting from $(ls "$b" | grep -E '^0\.0[0-9]+$' | sort -g | sed -n "${k}p")" "$b/log.2" \
            || { echo "$fmt: restart did not start from write $k"; head -20 "$b/log.2"; exit 1; }
        echo "$fmt, stopped at write $k ($tmid):"
        sameFields "$a" "$b" 0.04 $fields
    done
done
# the HDF5 files hold the same final state as well
/usr/bin/python3 - "$root/straight-hdf5" "$root/stop3-hdf5" <<'PY' || exit 1
import sys, os, h5py, numpy as np
def last(case):
    f = h5py.File(os.path.join(case, os.path.basename(case) + '.h5'), 'r')
    g = max((g for g in f if g.startswith('t')), key=lambda g: f[g].attrs['time'])
    return f[g]['soil']
a, b = last(sys.argv[1]), last(sys.argv[2])
for k in ('positions', 'U', 'sigma', 'rho'):
    assert np.array_equal(np.asarray(a[k]), np.asarray(b[k])), k
print('hdf5: the final states are identical')
PY
echo "restarts at every write reproduce the straight run"
