#!/bin/bash
# kickDriftKick on the waveReflection tutorial at dx = 20 mm (P and S pulses on a quiet and a rigid
# base, 4 runs, a few seconds): the energy balance closes within 1 % of the input work (the
# leap-frog's largest error is about 4 % here). It fails if the balance takes the stress power
# with the step's end stress instead of the middle's (docs/theory.md §3.3): then the error grows
# past 100 %.
set -u
. "$(dirname "$0")/caseTools.bash"
c=$(scratchCase waveReflection)
trap 'rm -rf "$c"' EXIT
cd "$c" || exit 1
sed -i 's/^integrator\( *\){ type [A-Za-z]*; }/integrator\1{ type kickDriftKick; }/' constant/cloudProperties
grep -q "type kickDriftKick" constant/cloudProperties || { echo "no integrator line to set"; exit 1; }
# (its validation's guards hold the leap-frog's values, so the Allrun itself reports FAIL on them)
./Allrun -dx 0.02 > log.Allrun 2>&1
[ "$(ls -d runs/*/validation 2>/dev/null | wc -l)" = 4 ] || { cat log.Allrun; exit 1; }
grep "energy balance" log.Allrun
grep -q "energy balance: largest error .*(goal <= 1 %: met)" log.Allrun || { echo "FAIL: the balance does not close"; exit 1; }
