#!/bin/bash
# The newmarkKobe tutorial (seconds): Allrun's validation decides (the rigid block against an
# independent implementation, the drift the processing leaves, Tm against numpy's FFT, the
# regression guard of PGA, PGV, Tm and D(ky) at 0.1 %); then Allclean leaves the files it started with.
set -u
. "$(dirname "$0")/caseTools.bash"
for app in motionInfo responseSpectrum newmark; do command -v $app > /dev/null || { echo "SKIP: $app"; exit 77; }; done
c=$(scratchCase newmarkKobe)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
./Allclean > /dev/null 2>&1
before=$(find . | sort)
./Allrun > log.Allrun 2>&1 || { cat log.Allrun; exit 1; }
grep -q "overall: PASS" validation/result.txt || { cat log.Allrun; exit 1; }
for f in validation/newmarkKobe.png postProcessing/motionInfo/RSN1114_KOBE_H1_processed.png \
    postProcessing/responseSpectrum/RSN1114_KOBE_H2_processed.png; do
    [ -s "$f" ] || { echo "FAIL: no $f"; exit 1; }
done
grep "overall" validation/result.txt
rm log.Allrun
./Allclean > /dev/null 2>&1
after=$(find . | sort)
[ "$before" = "$after" ] || { echo "FAIL: Allclean left:"; diff <(echo "$before") <(echo "$after"); exit 1; }
echo "Allclean: back to the files it started with"
