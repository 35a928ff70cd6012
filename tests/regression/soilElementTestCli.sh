#!/bin/bash
# soilElementTest on its example dictionary (elastic-perfectly-plastic clay, c = 10 kPa, G = 23 MPa):
# five amplitudes written to modulusDamping.dat; at ga = 1e-3 the damping is the closed form
# (2/pi)(1 - c/(G ga)) = 0.3608; a missing dictionary is a clear error that writes nothing.
set -u
. "$(dirname "$0")/caseTools.bash"
command -v soilElementTest >/dev/null || { echo "SKIP: soilElementTest is not built"; exit 77; }
c=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$c"' EXIT
mkdir -p "$c/system"
if (cd "$c" && soilElementTest > log.missing 2>&1); then echo "no error without a dictionary"; exit 1; fi
grep -q "cannot find" "$c/log.missing" || { cat "$c/log.missing"; exit 1; }
[ ! -d "$c/postProcessing" ] || { echo "wrote output on error"; exit 1; }
cp "$SGF_SOURCE_DIR/applications/utilities/soilElementTest/soilElementTestDict.example" "$c/system/soilElementTestDict"
(cd "$c" && soilElementTest > log 2>&1) || { cat "$c/log"; exit 1; }
f=$c/postProcessing/soilElementTest/0/modulusDamping.dat
[ "$(grep -vc '^#' "$f")" = 5 ] || { echo "expected 5 amplitudes"; cat "$f"; exit 1; }
awk '!/^#/ && $1 == 0.001 { d = $4 - 0.3608; if (d < 0) d = -d; exit !(d < 0.005) }' "$f" \
    || { echo "damping at 1e-3 is not the closed form 0.3608"; cat "$f"; exit 1; }
[ -s "$c/postProcessing/soilElementTest/0/stressStrain.dat" ] || { echo "no stressStrain.dat"; exit 1; }
cat "$f"
echo "soilElementTest CLI checks passed"
