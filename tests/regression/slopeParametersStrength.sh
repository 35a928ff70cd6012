#!/bin/bash
# The slopeParameters tutorial, coarse (./Allrun -coarse STUDY...: dx 2 cm to 10 s, through the record's
# strongest pulses): one point of each of Chen (2013) Chapter 4's studies, each with its regression guard
# on potentiometer 11 (validation/slopeParameters.py GUARD; README: the soft clay 5 % stronger, peak and
# residual, breaks every guard). This script runs the strength studies; slopeParametersModel.sh sources it
# for the others, so that ctest -j 2 runs the two halves side by side. The tutorial reads ../modelSlope,
# so both tutorials are copied.
set -u
studies=${studies:-residual plasticModulus peak}
. "$(dirname "${BASH_SOURCE[0]}")/caseTools.bash"
d=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$d"' EXIT
for t in modelSlope slopeParameters; do
    cp -r "$SGF_SOURCE_DIR/tutorials/$t" "$d/$t" && rm -rf "$d/$t/runs" "$d/$t/validation/"*.txt
done
cd "$d/slopeParameters" || exit 1
./Allrun -coarse $studies > log.Allrun 2>&1
status=$?
regressionValues log.Allrun
[ -f validation/coarse.txt ] || { cat log.Allrun; exit 1; }
cat validation/coarse.txt
[ $status = 0 ] && grep -q "overall: PASS" validation/coarse.txt
