#!/bin/bash
# setParticles -mesh on meshes made by Debian's real blockMesh (2-D and 3-D, two cellZones):
# one particle per cell at the cell centre, mass = density * cell volume (2-D: area), the
# cellZones' materials, the blockMesh mesh kept; the same blocks given to setParticles
# directly give the same particles; bad input writes nothing; results are never replaced
# without -overwrite. Exits 77 (skip) when blockMesh or /usr/bin/python3 is missing.
set -u

say() { echo "setParticlesBlockMesh: $*"; }
fail() { say "FAIL: $*"; exit 1; }

# --- programs ---
app=""
for c in "${SGF_BUILD_DIR:-}/setParticles" "${SGF_SOURCE_DIR:-}/platforms/linux64GccDPInt32Opt/bin/setParticles" \
         "$(dirname "$0")/../../build/setParticles"; do
    if [ -x "$c" ] && [ -f "$c" ]; then app=$c; break; fi
done
[ -n "$app" ] || fail "cannot find the setParticles executable (set SGF_BUILD_DIR; build it with ninja -C build setParticles)"
export WM_PROJECT_DIR=${WM_PROJECT_DIR:-/usr/share/openfoam}
if ! command -v blockMesh >/dev/null 2>&1; then
    say "SKIP: blockMesh is not installed (Debian: apt-get install openfoam)"; exit 77
fi
py=/usr/bin/python3
if [ ! -x "$py" ]; then say "SKIP: $py is missing (needed to read the written files)"; exit 77; fi

tmp=$(mktemp -d "${TMPDIR:-/tmp}/sgf-setParticlesBlockMesh.XXXXXX") || fail "mktemp"
trap 'rm -rf "$tmp"' EXIT

# --- cases: $1 = folder, $2 = dimension ---
makeCase() {
    local dir=$1 dim=$2 nz=1 z=0.2
    [ "$dim" = 3 ] && { nz=2; z=0.4; }
    mkdir -p "$dir/system"
    cat > "$dir/system/controlDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object controlDict; }
application sphGeoFoam; startFrom startTime; startTime 0; stopAt endTime; endTime 0.01;
deltaT 1e-5; writeControl runTime; writeInterval 0.005; writeFormat ascii; writePrecision 8;
EOF
    local geometry="convertToMeters 0.01;
vertices ( (0 0 0) (4 0 0) (4 1 0) (0 1 0) (0 0 $z) (4 0 $z) (4 1 $z) (0 1 $z)
           (4 2 0) (0 2 0) (4 2 $z) (0 2 $z) );
blocks ( hex (0 1 2 3 4 5 6 7) lower (20 5 $nz) simpleGrading (1 1 1)
         hex (3 2 8 9 7 6 10 11) upper (20 5 $nz) simpleGrading (1 1 1) );"
    cat > "$dir/system/blockMeshDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object blockMeshDict; }
$geometry
edges ();
boundary ( walls { type wall; faces ( (0 4 5 1) ); } );
EOF
    cat > "$dir/system/setParticlesDict" <<EOF
FoamFile { version 2.0; format ascii; class dictionary; object setParticlesDict; }
dimension $dim;
$geometry
materials { lower sand; upper clay; }
density   { sand 2000; clay 1500; }
initialStress { type geostatic; gravity (0 -9.81 0); K0 0.5; }
walls { floor { type plane; point (0 0 0); normal (0 1 0); min (0 0 0); max (4 0 $z); layers 2; } }
EOF
}

# --- checks of a written case ---
check() { # $1 = case, $2 = dimension, $3 = reference case for positions/masses (or "")
    "$py" - "$1" "$2" "$3" <<'EOF'
import os, re, sys
case, dim, ref = sys.argv[1], int(sys.argv[2]), sys.argv[3]
def body(path):
    t = open(path).read()
    i = t.index('FoamFile'); j = t.index('}', i)
    return re.sub(r'//[^\n]*', '', t[j + 1:])
def lst(path):
    b = body(path); return b[b.index('(') + 1:b.rindex(')')].split()
def positions(path):
    b = body(path); b = b[b.index('(') + 1:b.rindex(')')]
    return [tuple(map(float, m.group(1).split())) for m in re.finditer(r'\(([^()]*)\)\s*-?\d+', b)]
def die(msg): print('FAIL:', msg); sys.exit(1)
pm = os.path.join(case, 'constant/polyMesh')
note = re.search(r'nCells:\s*(\d+)', open(os.path.join(pm, 'owner')).read())
ncells = int(note.group(1))
zb = body(os.path.join(pm, 'cellZones'))
zoneOf = {}
for m in re.finditer(r'(\w+)\s*\{[^}]*cellLabels\s+List<label>\s*(\d+)\s*\(([^)]*)\)', zb):
    for c in m.group(3).split(): zoneOf[int(c)] = m.group(1)
if len(zoneOf) != ncells: die('cellZones cover %d of %d cells' % (len(zoneOf), ncells))
soil = os.path.join(case, '0/lagrangian/soil')
x = positions(os.path.join(soil, 'positions'))
if len(x) != ncells: die('%d particles for %d cells' % (len(x), ncells))
mat = [int(v) for v in lst(os.path.join(soil, 'material'))]
mass = [float(v) for v in lst(os.path.join(soil, 'mass'))]
props = open(os.path.join(case, '0/uniform/lagrangian/soil/cloudProperties')).read()
names = re.search(r'materials\s*\(([^)]*)\)', props).group(1).split()
if int(re.search(r'dimension\s+(\d)', props).group(1)) != dim: die('dimension in cloudProperties')
want = {'lower': 'sand', 'upper': 'clay'}
rho = {'sand': 2000.0, 'clay': 1500.0}
cell = (0.04 / 20) * (0.01 / 5) * (1.0 if dim == 2 else 0.004 / 2)
for i in range(ncells):
    m = names[mat[i]]
    if m != want[zoneOf[i]]: die('particle %d (cell of zone %s) has material %s' % (i, zoneOf[i], m))
    if abs(mass[i] - rho[m] * cell) > 1e-9 * rho[m] * cell: die('particle %d mass %g, expected %g' % (i, mass[i], rho[m] * cell))
    if dim == 2 and x[i][2] != 0: die('2-D particle %d has z = %g' % (i, x[i][2]))
    if (x[i][1] > 0.01) != (zoneOf[i] == 'upper'): die('particle %d at %s is not in its zone' % (i, x[i]))
total = sum(mass); expect = (2000 + 1500) * 0.04 * 0.01 * (1.0 if dim == 2 else 0.004)
if abs(total - expect) > 1e-9 * expect: die('total mass %g, expected %g' % (total, expect))
w = positions(os.path.join(case, '0/lagrangian/walls/positions'))
wd = [float(v) for v in lst(os.path.join(case, '0/lagrangian/walls/wallDistance'))]
if not w or any(abs(-p[1] - d) > 1e-12 for p, d in zip(w, wd)): die('wall particles are not at -wallDistance below y = 0')
if ref:
    rx = positions(os.path.join(ref, '0/lagrangian/soil/positions'))
    rm = [float(v) for v in lst(os.path.join(ref, '0/lagrangian/soil/mass'))]
    a = sorted(zip((tuple(round(c, 9) for c in p) for p in x), mass))
    b = sorted(zip((tuple(round(c, 9) for c in p) for p in rx), rm))
    if len(a) != len(b) or any(p != q or abs(m - n) > 1e-9 * m for (p, m), (q, n) in zip(a, b)):
        die('setParticles from blocks and -mesh from blockMesh give different particles')
print('ok: %d-D, %d cells = %d particles, zones -> materials %s, total mass %g kg, %d wall particles'
      % (dim, ncells, len(x), names, total, len(w)) + (', same as from blocks' if ref else ''))
EOF
}

for dim in 2 3; do
    c="$tmp/mesh$dim"; b="$tmp/blocks$dim"
    makeCase "$c" $dim; makeCase "$b" $dim
    blockMesh -case "$c" > "$c/log.blockMesh" 2>&1 || { tail -20 "$c/log.blockMesh"; fail "blockMesh failed ($dim-D)"; }
    cp "$c/constant/polyMesh/owner" "$tmp/owner.before"
    "$app" -case "$c" -mesh > "$c/log.setParticles" 2>&1 || { cat "$c/log.setParticles"; fail "setParticles -mesh failed ($dim-D)"; }
    grep -q '^End' "$c/log.setParticles" || fail "no End in log.setParticles"
    cmp -s "$c/constant/polyMesh/owner" "$tmp/owner.before" || fail "-mesh replaced the blockMesh mesh"
    "$app" -case "$b" > "$b/log.setParticles" 2>&1 || { cat "$b/log.setParticles"; fail "setParticles (blocks) failed ($dim-D)"; }
    check "$c" $dim "$b" || { cat "$c/log.setParticles"; fail "$dim-D case"; }
done

# --- bad input: clear message naming file and keyword, non-zero exit, nothing written ---
bad="$tmp/bad"; makeCase "$bad" 2
sed -i 's/materials { lower sand; upper clay; }/materials { lower sand; }/' "$bad/system/setParticlesDict"
blockMesh -case "$bad" > "$bad/log.blockMesh" 2>&1 || fail "blockMesh failed (bad case)"
if "$app" -case "$bad" -mesh > "$bad/log.setParticles" 2>&1; then fail "a zone without a material was accepted"; fi
grep -q "setParticlesDict:8: dictionary 'materials': zone 'upper'" "$bad/log.setParticles" \
    || { cat "$bad/log.setParticles"; fail "the message does not name the file, line, keyword and zone"; }
[ ! -e "$bad/0" ] && [ ! -e "$bad/case.foam" ] || fail "bad input wrote files"
say "ok: bad input: $(grep -m1 "setParticlesDict:8" "$bad/log.setParticles")"

# --- results beside the start folder are never replaced without -overwrite ---
c="$tmp/mesh2"; mkdir -p "$c/0.005/lagrangian/soil"; echo results > "$c/0.005/lagrangian/soil/positions"
if "$app" -case "$c" -mesh > "$c/log.again" 2>&1; then fail "replaced 0 although 0.005 holds results"; fi
grep -q -- "-overwrite" "$c/log.again" || fail "the refusal does not mention -overwrite"
"$app" -case "$c" -mesh -overwrite > "$c/log.overwrite" 2>&1 || { cat "$c/log.overwrite"; fail "-overwrite failed"; }
grep -q results "$c/0.005/lagrangian/soil/positions" || fail "-overwrite destroyed a later time folder"
say "ok: start folder with later results kept without -overwrite, replaced with it"
say "PASS"
