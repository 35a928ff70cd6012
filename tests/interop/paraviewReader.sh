#!/bin/bash
# Interop: Debian ParaView 5.11 (pvpython) reads the suite's output.
#  - OpenFOAM reader on an ascii and a binary case: every time (incl. 0), both
#    clouds, particle counts, array names and sample values (symmTensors come
#    back in VTK order xx yy zz xy yz xz).
#  - Xdmf3 reader on the HDF5/XDMF3 file: times, blocks, counts, vertex
#    cells, arrays and values (Tensor6 in stored order xx xy xz yy yz zz),
#    opened from another working directory (relative .h5 path).
# The synthetic case is written by unitTests --gtest_filter=CloudIOInterop.*
# Env: SGF_BUILD_DIR (required). Exit 0 pass, 77 skip, else fail.
set -u

PV=/usr/bin/pvpython
[ -x "$PV" ] || PV=$(command -v pvpython || true)
if [ -z "$PV" ] || [ ! -x "$PV" ]; then
    echo "SKIP: pvpython not found (Debian: apt-get install paraview)"
    exit 77
fi
if [ -z "${SGF_BUILD_DIR:-}" ]; then
    echo "FAIL: SGF_BUILD_DIR is not set"
    exit 1
fi
UT="$SGF_BUILD_DIR/tests/unitTests"
if [ ! -x "$UT" ]; then
    echo "FAIL: $UT is not built"
    exit 1
fi

WORK=$(mktemp -d "${TMPDIR:-/tmp}/sgf-paraviewReader.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT

if ! SGF_WRITE_TEST_CASE="$WORK/case" "$UT" --gtest_filter='CloudIOInterop.*' >"$WORK/gtest.log" 2>&1; then
    cat "$WORK/gtest.log"
    echo "FAIL: writing the synthetic case failed"
    exit 1
fi

cat >"$WORK/check.py" <<'EOF'
import json, sys
from paraview.simple import OpenFOAMReader, Xdmf3ReaderS
from paraview import servermanager as sm
from vtkmodules.vtkCommonDataModel import vtkCompositeDataSet

root = sys.argv[1]
exp = json.load(open(root + "/expected.json"))
fails = []
nchecks = [0]

def check(ok, msg):
    nchecks[0] += 1
    if not ok:
        fails.append(msg)
        print("FAIL:", msg)

def close(a, b):  # ParaView keeps float32 by default
    return abs(a - b) <= 2e-6 * max(1.0, abs(a), abs(b))

def leaves(d):
    out = []
    it = d.NewIterator()
    it.InitTraversal()
    while not it.IsDoneWithTraversal():
        md = it.GetCurrentMetaData()
        name = md.Get(vtkCompositeDataSet.NAME()) if md and md.Has(vtkCompositeDataSet.NAME()) else None
        out.append((name, it.GetCurrentDataObject()))
        it.GoToNextItem()
    return out

VTK_SYMM = [0, 3, 5, 1, 4, 2]  # VTK xx yy zz xy yz xz from OpenFOAM xx xy xz yy yz zz

def compare_block(tag, b, ce, te, symm_order):
    check(b.GetNumberOfPoints() == te["n"], f"{tag}: {b.GetNumberOfPoints()} points, expected {te['n']}")
    pd = b.GetPointData()
    names = {pd.GetArrayName(i) for i in range(pd.GetNumberOfArrays())}
    check(names == set(ce["fields"]), f"{tag}: arrays {sorted(names)}, expected {sorted(ce['fields'])}")
    if b.GetNumberOfPoints() != te["n"]:
        return
    for idx, s in te["samples"].items():
        i = int(idx)
        p = b.GetPoint(i)
        check(all(close(p[k], s["positions"][k]) for k in range(3)), f"{tag}: point {i} {p} != {s['positions']}")
        for f, kind in ce["fields"].items():
            a = pd.GetArray(f)
            if a is None:
                continue
            got = a.GetTuple(i)
            want = s[f]
            if kind == "symmTensor" and symm_order:
                want = [want[k] for k in symm_order]
            check(len(got) == len(want) and all(close(g, w) for g, w in zip(got, want)),
                  f"{tag}: {f}[{i}] = {got}, expected {want}")

tvals = [t["value"] for t in exp["times"]]
regions = ["lagrangian/" + c for c in exp["clouds"]]
allFields = set()
for ce in exp["clouds"].values():
    allFields |= set(ce["fields"])

for case in exp["cases"]:
    r = OpenFOAMReader(FileName=f"{root}/{case}/case.foam")
    r.SkipZeroTime = 0
    r.SMProxy.InvokeCommand("Refresh")
    r.UpdatePipelineInformation()
    avail = list(r.GetProperty("MeshRegions").Available)
    check(all(x in avail for x in regions), f"{case}: mesh regions {avail} lack {regions}")
    r.MeshRegions = regions
    r.Cachemesh = 0
    r.UpdatePipelineInformation()
    la = set(r.GetProperty("LagrangianArrays").Available)
    check(la == allFields, f"{case}: lagrangian arrays {sorted(la)}, expected {sorted(allFields)}")
    r.LagrangianArrays = sorted(la)
    got = list(r.TimestepValues)
    check(len(got) == len(tvals) and all(close(a, b) for a, b in zip(got, tvals)), f"{case}: times {got} != {tvals}")
    for t in exp["times"]:
        r.UpdatePipeline(t["value"])
        blocks = {n: b for n, b in leaves(sm.Fetch(r))}
        for cloud, ce in exp["clouds"].items():
            tag = f"{case} t={t['name']} {cloud}"
            check(cloud in blocks, f"{tag}: no block (blocks {list(blocks)})")
            if cloud in blocks:
                compare_block(tag, blocks[cloud], ce, ce["times"][t["name"]], VTK_SYMM)
    print(f"OpenFOAM reader, {case} case: {len(exp['times'])} times x {len(exp['clouds'])} clouds checked")

x = Xdmf3ReaderS(FileName=[f"{root}/{exp['xdmf']}"])
x.UpdatePipelineInformation()
got = list(x.TimestepValues)
check(len(got) == len(tvals) and all(close(a, b) for a, b in zip(got, tvals)), f"xdmf: times {got} != {tvals}")
for t in exp["times"]:
    x.UpdatePipeline(t["value"])
    blocks = [b for _, b in leaves(sm.Fetch(x))]
    check(len(blocks) == len(exp["clouds"]), f"xdmf t={t['name']}: {len(blocks)} blocks")
    for b, (cloud, ce) in zip(blocks, exp["clouds"].items()):
        tag = f"xdmf t={t['name']} {cloud}"
        te = ce["times"][t["name"]]
        check(b.GetNumberOfCells() == te["n"], f"{tag}: {b.GetNumberOfCells()} vertex cells, expected {te['n']}")
        compare_block(tag, b, ce, te, None)
print(f"Xdmf3 reader: {len(exp['times'])} times x {len(exp['clouds'])} clouds checked")

print(f"{nchecks[0]} checks, {len(fails)} failed")
print("RESULT:", "FAIL" if fails else "PASS")
sys.exit(1 if fails else 0)
EOF

# Run from another folder: the .xmf must resolve its relative .h5 path itself.
cd / || exit 1
"$PV" "$WORK/check.py" "$WORK/case" >"$WORK/pv.log" 2>&1
rc=$?
cat "$WORK/pv.log"
if [ $rc -ne 0 ] || ! grep -q '^RESULT: PASS' "$WORK/pv.log"; then
    echo "FAIL: ParaView checks failed (rc $rc)"
    exit 1
fi
echo "PASS"
exit 0
