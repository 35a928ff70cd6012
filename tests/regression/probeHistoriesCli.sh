#!/bin/bash
# probeHistories on a tiny synthetic case (written by the unit-test binary:
# ProbeHistoriesWriteCase.* with PROBE_CASE_DIR): exit status, log, the file
# layout of OpenFOAM's probes (checked with awk), -time, -latestTime, errors.
# Needs SGF_BUILD_DIR (set by ctest); exits 77 (skip) when the binaries are missing.
set -u
here=$(cd "$(dirname "$0")" && pwd)
build=${SGF_BUILD_DIR:-$here/../../build}
unit=$(find "$build" -name unitTests -type f -perm -u+x 2>/dev/null | head -n1)
app=$(find "$build" -name probeHistories -type f -perm -u+x 2>/dev/null | head -n1)
if [ -z "$unit" ] || [ -z "$app" ]; then
    echo "SKIP: unitTests or probeHistories not built under $build"
    exit 77
fi

work=$(mktemp -d "${TMPDIR:-/tmp}/probeHistoriesCli.XXXXXX")
trap 'rm -rf "$work"' EXIT
case=$work/probeCase
fails=0
fail() { echo "FAIL: $*"; fails=$((fails + 1)); }

PROBE_CASE_DIR=$case "$unit" --gtest_filter='ProbeHistoriesWriteCase.*' >"$work/log.writeCase" 2>&1 \
    || { cat "$work/log.writeCase"; echo "FAIL: cannot write the case"; exit 1; }
[ -f "$case/system/probeHistoriesDict" ] || { echo "FAIL: no case written"; exit 1; }

# --- all times ---
if ! "$app" -case "$case" >"$work/log.all" 2>&1; then cat "$work/log.all"; fail "probeHistories exited non-zero"; fi
grep -q '^Application : probeHistories' "$work/log.all" || fail "no banner"
grep -q '^Times: 0 0.1 0.2 0.3 0.4' "$work/log.all" || fail "times processed not listed"
grep -q '^Time = 0.4' "$work/log.all" || fail "no 'Time = 0.4'"
grep -q '^End' "$work/log.all" || fail "no End"
out=$case/postProcessing/probeHistories/0
for f in U displacement displacement_x sigma_xy p acceleration epsilonP; do
    [ -f "$out/$f" ] || fail "missing $out/$f"
done

# layout: 3 probe lines, the Probe and Time header lines, then rows of time + one value per probe
check_layout() { # file nComponents nRows firstTime
    awk -v nc="$2" -v nr="$3" -v t0="$4" '
        NR <= 3 { if ($1 != "#" || $2 != "Probe" || $3 != NR - 1 || $4 !~ /^\(/) { print "bad probe line " NR ": " $0; bad = 1 } next }
        NR == 4 { if ($0 !~ /^#       Probe             0             1             2$/) { print "bad Probe header: " $0; bad = 1 } next }
        NR == 5 { if ($1 != "#" || $2 != "Time" || NF != 2) { print "bad Time header: " $0; bad = 1 } next }
        { rows++; if (rows == 1 && $1 != t0) { print "first time " $1 " != " t0; bad = 1 }
          if (NF != 1 + 3 * nc) { print "row " rows " has " NF " fields: " $0; bad = 1 }
          if (nc == 3 && ($2 !~ /^\(/ || $4 !~ /\)$/)) { print "row " rows " not (x y z): " $0; bad = 1 } }
        END { if (rows != nr) { print "rows " rows " != " nr; bad = 1 } exit bad }' "$1" \
        || fail "layout of $1"
}
check_layout "$out/U" 3 5 0
check_layout "$out/acceleration" 3 5 0
check_layout "$out/displacement_x" 1 5 0
check_layout "$out/epsilonP" 1 5 0
check_layout "$out/sigma_xy" 1 5 0
grep -q '^# Probe 0 (0.0201 0 0)  # crest: particle origId 2' "$out/U" || fail "crest probe line: $(head -n1 "$out/U")"

# values: U = (1 2 0) everywhere, nan beyond the support (a warning says so); epsilonP = 0.001 i + t
grep -q "^Warning: point probe 'away': no particle came inside its support" "$work/log.all" || fail "no warning of the nan probe"
awk 'NR > 5 { if ($2 != "(1" || $3 != "2" || $4 != "0)" || $5 != "(1" || $8 != "(nan" || $10 != "nan)") { print "U row: " $0; bad = 1 } }
     END { exit bad }' "$out/U" || fail "U values"
awk 'NR > 5 { if ($2 != "(0" || $3 != "0" || $4 != "0)" || $5 != "(0") { print "acceleration row: " $0; bad = 1 } }
     END { exit bad }' "$out/acceleration" || fail "acceleration values"
awk 'NR > 5 { e2 = 0.002 + $1; e1 = 0.001 + $1
              if ($2 - e2 > 1e-6 || e2 - $2 > 1e-6 || $3 - e1 > 1e-6 || e1 - $3 > 1e-6 || $4 != "nan") { print "epsilonP row: " $0; bad = 1 } }
     END { exit bad }' "$out/epsilonP" || fail "epsilonP values"
awk 'NR > 5 { if ($2 != 30 || $3 != 30) { print "sigma_xy row: " $0; bad = 1 } } END { exit bad }' "$out/sigma_xy" \
    || fail "sigma_xy values"
awk 'NR > 5 { if ($2 != 600) { print "p row: " $0; bad = 1 } } END { exit bad }' "$out/p" || fail "p values"

# --- -time and -latestTime ---
"$app" -case "$case" -time 0.2:0.3 >"$work/log.range" 2>&1 || fail "-time 0.2:0.3 exited non-zero"
check_layout "$case/postProcessing/probeHistories/0.2/U" 3 2 0.2
"$app" -case "$case" -latestTime >"$work/log.latest" 2>&1 || fail "-latestTime exited non-zero"
check_layout "$case/postProcessing/probeHistories/0.4/epsilonP" 1 1 0.4

# --- errors: non-zero exit and a located message ---
expect_error() { # pattern args...
    local pat=$1; shift
    if "$app" -case "$case" "$@" >"$work/log.err" 2>&1; then fail "$* should fail"; return; fi
    grep -q -- "$pat" "$work/log.err" || { cat "$work/log.err"; fail "$*: no '$pat'"; }
}
expect_error "badFieldDict:1: keyword 'fields'" -dict system/badFieldDict
expect_error "unknown field 'nothing'" -dict system/badFieldDict
expect_error "displacement" -dict system/badFieldDict
expect_error "badTypeDict:4: keyword 'type'" -dict system/badTypeDict
expect_error "farDict:4: keyword 'location' in 'probes/far'" -dict system/farDict
expect_error "particle probe 'far' at (1000 0 0) is 999.98 m from the nearest particle of cloud soil at time 0 (origId 2 at (0.02 0 0))" -dict system/farDict
expect_error "farther than maxDistance 0.03 m (3 particle spacings of 0.01 m" -dict system/farDict
expect_error "no time selected" -time 9
expect_error "unknown option '-bogus'" -bogus

if [ "$fails" -ne 0 ]; then echo "$fails check(s) failed"; exit 1; fi
echo "probeHistoriesCli: all checks passed"
