#!/bin/bash
# Interop: Debian ParaView 5.11's OpenFOAM reader opens a case decomposed by decomposeParticles as a
# decomposed case (CaseType 'Decomposed Case'): every time, both clouds, the particle count of the
# serial case and the same set of values (positions and a field, in any order).
set -u
. "$(dirname "$0")/../regression/caseTools.bash"
PV=/usr/bin/pvpython
[ -x "$PV" ] || { echo "SKIP: pvpython not found (Debian: apt-get install paraview)"; exit 77; }
c=$(scratchCase granularColumn2D)
trap 'rm -rf "$c"' EXIT
prepareColumn "$c" 0.002 0.002
cd "$c" || exit 1
sphGeoFoam > log.sphGeoFoam 2>&1 || { tail -20 log.sphGeoFoam; exit 1; }
{ foamHeader decomposeParDict; echo "numberOfSubdomains 3;"; echo "method recursiveBisection;"; } > system/decomposeParDict
decomposeParticles > log.decompose 2>&1 || { cat log.decompose; exit 1; }
cat > check.py <<'PY'
import sys
from paraview.simple import OpenFOAMReader
from paraview import servermanager as sm
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet
from vtkmodules.util.numpy_support import vtk_to_numpy
import numpy as np

def clouds(case_type):
    r = OpenFOAMReader(FileName="case.foam")
    r.CaseType = case_type
    r.SkipZeroTime = 0
    r.SMProxy.InvokeCommand("Refresh")
    r.UpdatePipelineInformation()
    r.MeshRegions = [x for x in r.GetProperty("MeshRegions").Available if x.startswith("lagrangian/")]
    r.UpdatePipelineInformation()
    r.LagrangianArrays = list(r.GetProperty("LagrangianArrays").Available)
    out = {}
    for t in r.TimestepValues:
        r.UpdatePipeline(t)
        d = sm.Fetch(r)
        it = d.NewIterator(); it.InitTraversal()
        while not it.IsDoneWithTraversal():
            md = it.GetCurrentMetaData(); b = it.GetCurrentDataObject()
            name = md.Get(vtkCompositeDataSet.NAME())
            if b is not None and b.GetNumberOfPoints() > 0 and name in ("soil", "walls"):
                pts = vtk_to_numpy(b.GetPoints().GetData()).astype(float)
                m = vtk_to_numpy(b.GetPointData().GetArray("mass")).astype(float)
                key = (round(t, 9), name)
                prev = out.get(key, np.zeros((0, 4)))
                out[key] = np.vstack([prev, np.column_stack([pts, m])])
            it.GoToNextItem()
    return out

serial, dec = clouds("Reconstructed Case"), clouds("Decomposed Case")
fails = 0
for key in sorted(serial):
    a, b = serial[key], dec.get(key, np.zeros((0, 4)))
    same = len(a) == len(b) and np.array_equal(a[np.lexsort(a.T[::-1])], b[np.lexsort(b.T[::-1])])
    print(f"t = {key[0]} {key[1]}: serial {len(a)} particles, decomposed {len(b)}: {'same' if same else 'DIFFERENT'}")
    fails += not same
fails += len(serial) < 4 or set(serial) != set(dec)
sys.exit(1 if fails else 0)
PY
"$PV" check.py > log.pv 2>&1; rc=$?
grep -E '^t = ' log.pv
[ $rc = 0 ] || { tail -20 log.pv; echo "FAIL: ParaView's decomposed case differs from the serial case"; exit 1; }
echo "ParaView reads the 3-processor case as the serial one"
