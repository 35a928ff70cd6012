#!/bin/bash
# sphGeoFoam -parallel (docs/parallel.md) on the coarse 2-D column, 0.2 s (the gate lifts, the soil
# runs out and particles cross the cuts): 2 processes against the serial run (positions and
# velocities reconstructed; they differ only in the order of the sums, where a partner on another
# process comes after the walls: stated tolerance 1e-9 m and 1e-6 m/s); the same 2-process run again
# bit for bit; 2 processes x 2 threads bit for bit as 2 x 1; a run whose cuts are refitted as the
# shares drift (maxImbalance); SIGTERM (the same time written by every process); kickDriftKick on 3
# processes (more than the cores) against its serial run; a decomposed case restarted from its
# latest time; and the
# errors: a process count that is not the case's, -parallel without processor folders.
set -u
. "$(dirname "$0")/caseTools.bash"
command -v mpirun > /dev/null || { echo "SKIP: mpirun not found (Debian: openmpi-bin)"; exit 77; }
[ -f "$SGF_BUILD_DIR/openmpi/libsgfPstream.so" ] || { echo "SKIP: no MPI libsgfPstream built (libopenmpi-dev)"; exit 77; }
fail() { echo "FAIL: $*"; exit 1; }
export OMPI_ALLOW_RUN_AS_ROOT=1 OMPI_ALLOW_RUN_AS_ROOT_CONFIRM=1 OMPI_MCA_mpi_yield_when_idle=1
mpi() {  # mpi N CASE [args]: sphGeoFoam -parallel on N processes in CASE, log CASE/log.parallel
    local n=$1 c=$2; shift 2
    (cd "$c" && LD_LIBRARY_PATH="$SGF_BUILD_DIR/openmpi:$SGF_BUILD_DIR:${LD_LIBRARY_PATH:-}" \
        mpirun --oversubscribe -np "$n" sphGeoFoam -parallel "$@" > log.parallel 2>&1)
}

base=$(scratchCase granularColumn2D)
trap 'rm -rf "$base" "$base".*' EXIT
prepareColumn "$base" 0.2 0.1
# the function objects of a parallel run reduce over the processes: the floor's load and the
# energy balance too
sed -i 's|^    front { type runout;|    floor { type wallLoads; walls (floor); executeInterval 20; }\n    energy { type energyBalance; executeInterval 20; }\n&|' \
    "$base/system/controlDict"
grep -q 'type energyBalance' "$base/system/controlDict" || fail "no function objects added"
copy() { rm -rf "$base.$1" && cp -r "$base" "$base.$1" && echo "$base.$1"; }
decompose() {  # decompose CASE N METHOD [COEFFS]
    { foamHeader decomposeParDict; echo "numberOfSubdomains $2;"; echo "method $3;"; echo "${4:-}"; } \
        > "$1/system/decomposeParDict"
    (cd "$1" && decomposeParticles -force > log.decompose 2>&1) || { cat "$1/log.decompose"; fail "decomposeParticles"; }
}
compare() {  # compare SERIAL PARALLEL TIME: reconstruct PARALLEL's TIME, positions and U against SERIAL's
    (cd "$2" && rm -rf "$3" && reconstructParticles -time "$3" > log.reconstruct 2>&1) || fail "reconstructParticles"
    /usr/bin/python3 - "$1/$3/lagrangian/soil" "$2/$3/lagrangian/soil" <<'EOF'
import struct, sys
def read(f):
    s = open(f, "rb").read()
    i = s.index(b"\n(", s.index(b"}"))
    n = int(s[:i].split()[-1])
    body = s[i:]
    if b"positions" in f.encode():
        return [struct.unpack_from("<3d", body, 4 + 31 * k) for k in range(n)]
    return [struct.unpack_from("<3d", body, 2 + 24 * k) for k in range(n)]
for field, tol in (("positions", 1e-9), ("U", 1e-6)):
    a, b = read(sys.argv[1] + "/" + field), read(sys.argv[2] + "/" + field)
    d = max(abs(p - q) for u, v in zip(a, b) for p, q in zip(u, v)) if len(a) == len(b) else float("inf")
    print(f"  {field}: {len(a)} particles, largest difference {d:.2e} (tolerance {tol:g})")
    if not d <= tol:
        raise SystemExit(1)
print(f"  run-out front: serial {max(p[0] for p in a):.12f} m, parallel {max(p[0] for p in b):.12f} m")
EOF
}

s=$(copy serial)
(cd "$s" && sphGeoFoam > log.serial 2>&1) || { tail "$s/log.serial"; fail "serial run"; }
p=$(copy p2)
decompose "$p" 2 recursiveBisection
mpi 2 "$p" || { tail -20 "$p/log.parallel"; fail "2-process run"; }
grep '^Parallel:' "$p/log.parallel"
echo "2 processes against the serial run (leapFrog):"
compare "$s" "$p" 0.2 || fail "2 processes differ from the serial run"
/usr/bin/python3 - "$s/postProcessing" "$p/postProcessing" <<'EOF' || fail "the function objects differ"
import sys
for fo in ("info/0/cloudInfo.dat", "front/0/runout.dat", "floor/0/wallLoads.dat", "energy/0/energyBalance.dat"):
    rows = [[[float(v) for v in l.split()] for l in open(f"{d}/{fo}") if not l.startswith("#")] for d in sys.argv[1:]]
    a, b = rows
    scale = max(abs(v) for r in a for v in r[1:]) or 1
    d = max(abs(x - y) for r, q in zip(a, b) for x, y in zip(r, q)) if len(a) == len(b) and a else float("inf")
    print(f"  {fo.split('/')[0]}: {len(a)} rows, largest difference {d:.2e} ({d / scale:.1e} of its largest value)")
    if not d <= 1e-8 * scale:
        raise SystemExit(1)
EOF
q=$(copy p2again)
decompose "$q" 2 recursiveBisection
mpi 2 "$q" || fail "second 2-process run"
diff -r "$p/processor0/0.2" "$q/processor0/0.2" > /dev/null && diff -r "$p/processor1/0.2" "$q/processor1/0.2" > /dev/null \
    || fail "two 2-process runs differ"
echo "the same 2-process run again: bit for bit"
t=$(copy p2threads)
decompose "$t" 2 recursiveBisection
(export OMP_NUM_THREADS=2; mpi 2 "$t") || fail "2 x 2 run"
diff -r "$p/processor1/0.2" "$t/processor1/0.2" > /dev/null || fail "2 processes x 2 threads differ from 2 x 1"
echo "2 processes x 2 threads: bit for bit as 2 x 1"

# rebalancing: simple cuts and maxImbalance 0.01; the run-out's drift past it refits the cuts
b=$(copy rebalance)
decompose "$b" 2 simple "simpleCoeffs { n (2 1 1); } maxImbalance 0.01;"
mpi 2 "$b" || { tail -20 "$b/log.parallel"; fail "rebalancing run"; }
grep -q '^Rebalanced: ' "$b/log.parallel" || fail "no rebalancing at maxImbalance 0.01"
echo "$(grep -m1 '^Rebalanced: ' "$b/log.parallel"), against the serial run:"
compare "$s" "$b" 0.2 || fail "the rebalanced run differs"

# restart of the decomposed case from its latest time (0.1), against the run straight through
r=$(copy restart)
decompose "$r" 2 recursiveBisection
setEntry "$r/system/controlDict" endTime 0.1
mpi 2 "$r" || fail "restart: first part"
setEntry "$r/system/controlDict" endTime 0.2
setEntry "$r/system/controlDict" startFrom latestTime
mpi 2 "$r" || fail "restart: second part"
grep -q "starting from 0.1" "$r/log.parallel" || fail "the restart did not start from 0.1"
echo "restarted at 0.1 against the 2-process run straight through:"
compare "$p" "$r" 0.2 || fail "the restarted run differs"

# SIGTERM to mpirun: every process writes the same time and stops (the signal is reduced)
g=$(copy signal)
decompose "$g" 2 recursiveBisection
setEntry "$g/system/controlDict" endTime 10
(cd "$g" && LD_LIBRARY_PATH="$SGF_BUILD_DIR/openmpi:$SGF_BUILD_DIR:${LD_LIBRARY_PATH:-}" \
    exec mpirun --oversubscribe -np 2 sphGeoFoam -parallel > log.parallel 2>&1) &
pid=$!
for _ in $(seq 1 60); do [ -d "$g/processor1/0.1" ] && break; sleep 0.5; done
kill -TERM $pid; wait $pid
grep -q "Signal received" "$g/log.parallel" || { tail "$g/log.parallel"; fail "SIGTERM: no 'Signal received'"; }
l0=$(ls "$g/processor0" | grep -v constant | sort -g | tail -1); l1=$(ls "$g/processor1" | grep -v constant | sort -g | tail -1)
[ "$l0" = "$l1" ] && [ "$l0" != 0.1 ] && [ -f "$g/processor1/$l1/uniform/time" ] \
    || fail "SIGTERM: the processes' latest times differ ($l0, $l1) or none was written"
echo "SIGTERM: both processes wrote time $l0 and stopped"

# kickDriftKick on 3 processes (oversubscribed), simple cuts
k=$(copy kdkSerial)
sed -i 's/^integrator\( *\){ type [A-Za-z]*; }/integrator\1{ type kickDriftKick; }/' "$k/constant/cloudProperties"
(cd "$k" && sphGeoFoam > log.serial 2>&1) || fail "kickDriftKick serial run"
k3=$(copy kdk3)
sed -i 's/^integrator\( *\){ type [A-Za-z]*; }/integrator\1{ type kickDriftKick; }/' "$k3/constant/cloudProperties"
decompose "$k3" 3 simple "simpleCoeffs { n (3 1 1); }"
mpi 3 "$k3" || { tail -20 "$k3/log.parallel"; fail "kickDriftKick 3-process run"; }
echo "3 processes against the serial run (kickDriftKick):"
compare "$k" "$k3" 0.2 || fail "kickDriftKick on 3 processes differs"

# errors: nothing is written
e=$(copy errors)
decompose "$e" 2 recursiveBisection
before=$(find "$e" -type f | sort | xargs md5sum | md5sum)
mpi 3 "$e" && fail "3 processes on a 2-processor case ran"
grep -q "decomposed into 2 processor folders but the run has 3 processes" "$e/log.parallel" \
    || { cat "$e/log.parallel"; fail "no clear error for -np 3"; }
rm "$e/log.parallel"
[ "$(find "$e" -type f | sort | xargs md5sum | md5sum)" = "$before" ] || fail "the failed run changed the case"
echo "error as expected: $(grep -m1 'decomposed into' "$e"/log.* 2>/dev/null || echo '3 processes refused')"
n=$(copy notDecomposed)
mpi 2 "$n" && fail "-parallel without processor folders ran"
grep -q "no processor folders" "$n/log.parallel" || { cat "$n/log.parallel"; fail "no clear error without processor folders"; }
echo "error as expected: -parallel without processor folders"
echo "parallelColumn: all checks passed"
