#!/bin/bash
# setParticles on tutorials/granularColumn2D with the mistakes that used to fill the memory or
# pass unnoticed: a spacing of 1e-9 mm, a column 2^31 mm long, maxParticles below the count (each
# an error, at once, naming file:line: keyword, the count, the bytes and the limit; nothing
# written), a region outside the blocks (an error naming both boxes) and a region that selects
# no particle (a warning). The tutorial as it is gives no warning. A few seconds.
set -u
here=$(cd "$(dirname "$0")" && pwd)
. "$here/caseTools.bash"
c=$(scratchCase granularColumn2D)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }
cp system/setParticlesDict setParticlesDict.orig

expectError() {  # label pattern...: setParticles fails within seconds, writes nothing, says every pattern
    local label=$1; shift
    rm -rf 0
    # a memory cap and a time limit: were the count missing, this would allocate without end
    if (ulimit -v 4000000; timeout 60 setParticles > log.$label 2>&1); then fail "$label: setParticles succeeded"; fi
    [ -d 0 ] && fail "$label: wrote the time folder"
    local p
    for p in "$@"; do grep -q -F -- "$p" log.$label || fail "$label: no '$p' in: $(tail -n 3 log.$label)"; done
    echo "$label: $(grep -m1 'setParticlesDict:' log.$label)"
}

setParticles > log.default 2>&1 || fail "the tutorial does not set up: $(tail -n 3 log.default)"
grep -i warning log.default && fail "the tutorial gives a warning"

echo "dx 1e-9;" > system/resolution
expectError spacing "system/setParticlesDict:30: keyword 'blocks': the blocks make 2e+22 lattice points" \
    "200000000000 x 100000000000 cells of 1e-12 m" "bytes in setParticles" "more than the limit of" "'maxParticles N;'"

echo "dx 2.5;" > system/resolution
sed -i 's/^L .*/L               2147483648;/' system/setParticlesDict
expectError length "system/setParticlesDict:30: keyword 'blocks'" "858993459 x 40 cells of 0.0025 m" "17.2 TB"

cp setParticlesDict.orig system/setParticlesDict
echo "maxParticles 3000;" >> system/setParticlesDict
expectError maxParticles "3200 lattice points" "the limit of 3000 particles (maxParticles at" \
    "system/setParticlesDict:$(wc -l < system/setParticlesDict))" "raise maxParticles"

cp setParticlesDict.orig system/setParticlesDict
echo "regions ( box { min (300 0 0); max (400 100 0); action delete; } );" >> system/setParticlesDict
line=$(wc -l < system/setParticlesDict)
expectError outside "system/setParticlesDict:$line: keyword 'regions': region 0 (box) (action delete) lies entirely outside the domain" \
    "its box (0.3 0 0) (0.4 0.1 0) does not meet the bounding box of the blocks (0 0 0) (0.2 0.1 0)"

# between the lattice points (1.25, 3.75, ... mm): selects nothing, which may be meant
cp setParticlesDict.orig system/setParticlesDict
echo "regions ( box { min (0.2 0.2 0); max (0.8 0.8 0); action delete; } );" >> system/setParticlesDict
rm -rf 0
setParticles > log.empty 2>&1 || fail "empty region: setParticles failed: $(tail -n 3 log.empty)"
grep -q -F "Warning: region 0 (box) delete (" log.empty && grep -q -F "setParticlesDict:$line) selects no particle" log.empty \
    || fail "empty region: no warning naming it and its line"
grep -F "Warning: region" log.empty

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "setParticlesLimits: all checks passed"
