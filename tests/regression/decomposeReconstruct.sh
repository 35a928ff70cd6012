#!/bin/bash
# decomposeParticles and reconstructParticles on the coarse 2-D column (soil and ghost-wall clouds;
# time 0 binary from setParticles, the run's times ascii): for each method (simple, hierarchical,
# recursiveBisection) the round trip gives back every serial file byte for byte, and every particle
# sits in the part of the cuts its processor owns. Then the errors, each leaving what is there as it
# was: a second decomposition without -force, subdivisions that do not make numberOfSubdomains, a
# processor left without particles, a missing processor folder, one of another decomposition.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase granularColumn2D)
trap 'rm -rf "$c"' EXIT
prepareColumn "$c" 0.004 0.002
cd "$c" || exit 1
setEntry system/controlDict writeFormat ascii
sphGeoFoam > log.sphGeoFoam 2>&1 || { tail -20 log.sphGeoFoam; exit 1; }
times=$(ls -d [0-9]* | sort -g | tr '\n' ' ')
[ "$times" = "0 0.002 0.004 " ] || { echo "unexpected times: $times"; exit 1; }
mkdir serial && cp -r $times serial/

dict() {  # dict N METHOD [COEFFS]: system/decomposeParDict
    { foamHeader decomposeParDict; echo "numberOfSubdomains $1;"; echo "method $2;"; echo "${3:-}"; } \
        > system/decomposeParDict
}
fail() { echo "FAIL: $*"; exit 1; }
roundTrip() {  # roundTrip N METHOD [COEFFS]
    dict "$@"
    decomposeParticles -force > log.decompose 2>&1 || { cat log.decompose; fail "decomposeParticles ($2)"; }
    [ "$(ls -d processor* | wc -l)" = "$1" ] || fail "$2: $(ls -d processor* | wc -l) processor folders, expected $1"
    local k
    for k in $(seq 0 $(($1 - 1))); do
        [ -f processor$k/constant/polyMesh/points ] || fail "$2: processor$k has no polyMesh"
    done
    rm -rf $times
    reconstructParticles > log.reconstruct 2>&1 || { cat log.reconstruct; fail "reconstructParticles ($2)"; }
    diff -r serial/0 0 > /dev/null && diff -r serial/0.002 0.002 > /dev/null && diff -r serial/0.004 0.004 > /dev/null \
        || fail "$2: the reconstructed time folders differ from the serial ones"
    echo "$2 ($1 processors): $(grep -c 'particles$' log.decompose) processors listed, $(grep 'Largest share' log.decompose); round trip byte-identical"
}
roundTrip 2 simple "simpleCoeffs { n (2 1 1); }"
roundTrip 4 hierarchical "hierarchicalCoeffs { n (2 2 1); order yxz; }"
roundTrip 3 recursiveBisection

# every particle of each processor (soil and walls) lies in its own part of the cuts
/usr/bin/python3 - <<'EOF' || fail "a particle outside its processor's part"
import re, struct, glob
def nodes(text):
    out = {}
    for m in re.finditer(r"node(\d+) \{ (?:domain (\d+);|axis (\d); cuts \(([^)]*)\); children \(([^)]*)\);) \}", text):
        k = int(m.group(1))
        out[k] = (int(m.group(2)),) if m.group(2) else (int(m.group(3)), [float(v) for v in m.group(4).split()],
                                                         [int(v) for v in m.group(5).split()])
    return out
def owner(t, p):
    k = 0
    while len(t[k]) == 3:
        axis, cuts, ch = t[k]
        k = ch[sum(1 for c in cuts if c <= p[axis])]
    return t[k][0]
def positions(f):
    s = open(f, "rb").read()
    body = s[s.index(b"\n(", s.index(b"}")) :]
    n = int(s[: s.index(b"\n(", s.index(b"}"))].split()[-1])
    if b"format      binary" in s:
        return [struct.unpack_from("<3d", body, 4 + 31 * i) for i in range(n)]
    lines = body.split(b"\n")[2 : 2 + n]
    return [tuple(float(v) for v in l.strip(b"() 0").split()) for l in lines]
tree = nodes(open("processor0/constant/decomposition").read())
bad = checked = 0
for proc in sorted(glob.glob("processor*")):
    k = int(proc[9:])
    for f in glob.glob(proc + "/*/lagrangian/*/positions"):
        for p in positions(f):
            checked += 1
            bad += owner(tree, p) != k
print(f"ownership: {checked} particle positions checked, {bad} outside their processor's part")
raise SystemExit(bad != 0 or checked == 0)
EOF

# errors: each names the file, line or folder, and leaves the processor folders as they were
sum() { find processor* -type f | sort | xargs md5sum | md5sum; }
before=$(sum)
expectError() {  # expectError PATTERN COMMAND...
    local p=$1; shift
    if "$@" > log.err 2>&1; then fail "$* succeeded (expected: $p)"; fi
    grep -q -- "$p" log.err || { cat log.err; fail "$*: no '$p' in the message"; }
    [ "$(sum)" = "$before" ] || fail "$*: the processor folders changed"
    echo "error as expected: $(grep -m1 -A1 'FATAL' log.err | tail -1)"
}
expectError "already decomposed" decomposeParticles
dict 4 simple "simpleCoeffs { n (2 1 1); }"
expectError "decomposeParDict:10: .*makes 2 subdomains, numberOfSubdomains is 4" decomposeParticles -force
dict 2 simple "simpleCoeffs { n (1 1 2); }"
expectError "leaves processor 1 without particles" decomposeParticles -force
dict 2 simpel
expectError "unknown decomposition method type 'simpel' (did you mean 'simple'?)" decomposeParticles -force
mv processor1 p1; before=$(sum)
expectError "processor1 is missing" reconstructParticles
mv p1 processor1; before=$(sum)
mkdir other && cp -r serial/0 other/ && cp -r constant system other/
dict 2 recursiveBisection; cp system/decomposeParDict other/system/
(cd other && decomposeParticles > log 2>&1) || { cat other/log; fail "decomposing the other case"; }
rm -rf processor1 && cp -r other/processor1 processor1; before=$(sum)
expectError "of another decomposition" reconstructParticles
echo "decomposeReconstruct: all checks passed"
