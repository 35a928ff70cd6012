#!/bin/bash
# outputFormat hdf5: one <case>.h5 + .xmf per run; a restart continues from the HDF5 file and
# reproduces the foam-format run; probeHistories reads it; ParaView's XDMF3 reader opens it.
set -u
. "$(dirname "$0")/caseTools.bash"
a=$(scratchCase granularColumn2D); b=$(scratchCase granularColumn2D)
trap 'rm -rf "$a" "$b"' EXIT
for c in "$a" "$b"; do prepareColumn "$c" 0.02 0.01; done
sed -i 's/^writeFormat .*/&\noutputFormat hdf5;/' "$b/system/controlDict"
(cd "$a" && sphGeoFoam > log.1 2>&1) || { tail "$a/log.1"; exit 1; }
setEntry "$b/system/controlDict" endTime 0.01
(cd "$b" && sphGeoFoam > log.1 2>&1) || { tail "$b/log.1"; exit 1; }
setEntry "$b/system/controlDict" endTime 0.02
(cd "$b" && sphGeoFoam > log.2 2>&1) || { tail "$b/log.2"; exit 1; }
name=$(basename "$b")
[ -f "$b/$name.h5" ] && [ -f "$b/$name.xmf" ] || { echo "no $name.h5/.xmf"; ls "$b"; exit 1; }
[ ! -e "$b/0.02/lagrangian/soil/positions" ] || { echo "hdf5 mode wrote foam particle files"; exit 1; }
/usr/bin/python3 - "$a" "$b/$name.h5" <<'PY' || exit 1
import sys, h5py, numpy as np
sys.path.insert(0, __import__('os').environ['SGF_SOURCE_DIR'] + '/etc/python')
import sgfcase
ref = sgfcase.read_cloud(sys.argv[1], '0.02')
f = h5py.File(sys.argv[2], 'r')
groups = sorted((g for g in f if g.startswith('t')), key=lambda g: f[g].attrs['time'])
times = [float(f[g].attrs['time']) for g in groups]
print('hdf5 times', times)
assert len(times) == 3 and abs(times[-1] - 0.02) < 1e-12, times
last = f[groups[-1]]['soil']
for k in ('positions', 'U', 'sigma'):
    a = np.asarray(last[k]); r = ref[k]
    assert a.shape == r.shape, (k, a.shape, r.shape)
    assert np.array_equal(a, r), (k, np.abs(a - r).max())
    print('identical after an HDF5 restart:', k)
PY
cat > "$b/system/probeHistoriesDict" <<'PD'
fields (U epsilonP);
probes { c { type particle; location (0.195 0.095 0); } }
PD
(cd "$b" && "$SGF_BUILD_DIR/probeHistories" > log.probe 2>&1) || { tail "$b/log.probe"; exit 1; }
rows=$(grep -vc '^#' "$b/postProcessing/probeHistories/0/U")
[ "$rows" = 3 ] || { echo "probeHistories from HDF5: $rows rows, expected 3"; exit 1; }
if command -v pvpython >/dev/null; then
    pvpython - "$b/$name.xmf" <<'PV' || exit 1
import sys
from paraview.simple import Xdmf3ReaderS
r = Xdmf3ReaderS(FileName=[sys.argv[1]])
r.UpdatePipelineInformation()
ts = list(r.TimestepValues)
r.UpdatePipeline(ts[-1])
n = r.GetDataInformation().GetNumberOfPoints()
print('ParaView XDMF3: times', ts, 'points at the last time', n)
assert len(ts) == 3 and n > 0
PV
else
    echo "note: pvpython not installed, XDMF check skipped"
fi
echo "hdf5 output, restart, probeHistories: ok"
