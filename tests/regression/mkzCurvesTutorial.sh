#!/bin/bash
# The mkzCurves tutorial: soilElementTest's G/Gmax and damping within 2 % of the closed-form
# MKZ/Masing curves at every amplitude (its validation decides).
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase mkzCurves)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
soilElementTest > log.soilElementTest 2>&1 || { cat log.soilElementTest; exit 1; }
/usr/bin/python3 validation/validate.py
