#!/bin/bash
# Interop: Debian's OpenFOAM v1912 foamToVTK converts the suite's ascii and
# binary lagrangian cases: VTK/lagrangian/<cloud>/<cloud>.vtp.series lists
# every time, each .vtp has the written particle count and arrays, and (when
# VTK's Python modules are there) sample values match (foamToVTK writes
# float32; symmTensors in VTK order xx yy zz xy yz xz).
# The synthetic case is written by unitTests --gtest_filter=CloudIOInterop.*
# Env: SGF_BUILD_DIR (required). Exit 0 pass, 77 skip, else fail.
set -u

if ! command -v foamToVTK >/dev/null 2>&1; then
    echo "SKIP: foamToVTK not found (Debian: apt-get install openfoam)"
    exit 77
fi
export WM_PROJECT_DIR=/usr/share/openfoam
if [ ! -d "$WM_PROJECT_DIR/etc" ]; then
    echo "SKIP: $WM_PROJECT_DIR/etc missing: OpenFOAM programs cannot start"
    exit 77
fi
PY=/usr/bin/python3
[ -x "$PY" ] || PY=$(command -v python3 || true)
if [ -z "$PY" ]; then
    echo "SKIP: no python3 to check the output"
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

WORK=$(mktemp -d "${TMPDIR:-/tmp}/sgf-foamToVTK.XXXXXX") || exit 1
trap 'rm -rf "$WORK"' EXIT

if ! SGF_WRITE_TEST_CASE="$WORK/case" "$UT" --gtest_filter='CloudIOInterop.*' >"$WORK/gtest.log" 2>&1; then
    cat "$WORK/gtest.log"
    echo "FAIL: writing the synthetic case failed"
    exit 1
fi

for c in ascii binary; do
    if ! (cd "$WORK/case/$c" && foamToVTK >log.foamToVTK 2>&1); then
        tail -30 "$WORK/case/$c/log.foamToVTK"
        echo "FAIL: foamToVTK failed on the $c case"
        exit 1
    fi
done

cat >"$WORK/check.py" <<'EOF'
import json, os, re, sys

root = sys.argv[1]
exp = json.load(open(os.path.join(root, "expected.json")))
try:
    from vtkmodules.vtkIOXML import vtkXMLPolyDataReader
except ImportError:
    vtkXMLPolyDataReader = None
    print("note: no VTK Python modules, checking counts and names only")

fails = []
nchecks = [0]

def check(ok, msg):
    nchecks[0] += 1
    if not ok:
        fails.append(msg)
        print("FAIL:", msg)

def close(a, b, scale):
    return abs(a - b) <= 2e-6 * max(1.0, abs(a), abs(b), scale)

VTK_SYMM = [0, 3, 5, 1, 4, 2]

for case in exp["cases"]:
    for cloud, ce in exp["clouds"].items():
        d = os.path.join(root, case, "VTK", "lagrangian", cloud)
        sfile = os.path.join(d, cloud + ".vtp.series")
        check(os.path.isfile(sfile), f"{case}: {sfile} missing")
        if not os.path.isfile(sfile):
            continue
        files = json.load(open(sfile))["files"]
        for t in exp["times"]:
            tag = f"{case} t={t['name']} {cloud}"
            te = ce["times"][t["name"]]
            hit = [f for f in files if abs(f["time"] - t["value"]) <= 1e-9 * max(1, abs(t["value"]))]
            check(len(hit) == 1, f"{tag}: {len(hit)} entries in {sfile}")
            if len(hit) != 1:
                continue
            vtp = os.path.join(d, hit[0]["name"])
            text = open(vtp, "rb").read().decode("latin-1")
            m = re.search(r"NumberOfPoints=['\"](\d+)['\"]", text)
            n = int(m.group(1)) if m else -1
            check(n == te["n"], f"{tag}: {vtp} has {n} points, expected {te['n']}")
            names = set(re.findall(r"Name=['\"]([^'\"]+)['\"]", text)) - {"TimeValue", "Points"}
            check(names == set(ce["fields"]), f"{tag}: arrays {sorted(names)}, expected {sorted(ce['fields'])}")
            if vtkXMLPolyDataReader is None or n != te["n"]:
                continue
            r = vtkXMLPolyDataReader()
            r.SetFileName(vtp)
            r.Update()
            out = r.GetOutput()
            pd = out.GetPointData()
            for idx, s in te["samples"].items():
                i = int(idx)
                p = out.GetPoint(i)
                check(all(close(p[k], s["positions"][k], 1.0) for k in range(3)),
                      f"{tag}: point {i} {p} != {s['positions']}")
                for f, kind in ce["fields"].items():
                    a = pd.GetArray(f)
                    if a is None:
                        continue
                    got = a.GetTuple(i)
                    want = s[f] if kind != "symmTensor" else [s[f][k] for k in VTK_SYMM]
                    check(len(got) == len(want) and all(close(g, w, 0) for g, w in zip(got, want)),
                          f"{tag}: {f}[{i}] = {got}, expected {want}")
        print(f"foamToVTK, {case} case, cloud {cloud}: {len(exp['times'])} times checked")

print(f"{nchecks[0]} checks, {len(fails)} failed")
print("RESULT:", "FAIL" if fails else "PASS")
sys.exit(1 if fails else 0)
EOF

"$PY" "$WORK/check.py" "$WORK/case" >"$WORK/check.log" 2>&1
rc=$?
cat "$WORK/check.log"
if [ $rc -ne 0 ] || ! grep -q '^RESULT: PASS' "$WORK/check.log"; then
    echo "FAIL: foamToVTK output checks failed (rc $rc)"
    exit 1
fi
echo "PASS"
exit 0
