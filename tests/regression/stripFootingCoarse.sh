#!/bin/bash
# The stripFooting tutorial at dx = 12.2 cm (2 160 particles): a weightless phi = 0 clay under a
# rigid rough footing pushed down with a velocity history; the footing pressure from the
# wallLoads function object at 5 cm of settlement against Prandtl's (2 + pi) c is reported
# (-1.2 %); the regression guard decides: the pressure within 2 % of this build's 350.6 kPa
# (c +-5 % moves it +-4.95 %: README). Then the study's Chapter 4 case at 12.2 cm (Allrun -chapter4
# 0.122: 2 cm/s, c 69 -> 27 kPa, Hp -2e3 kPa): the peak and the pressure at 5 cm of the softening
# and viscoplastic clays within 2 % of this build's (c_f +5 % moves them more: README).
set -u
. "$(dirname "$0")/caseTools.bash"
tutorialCase stripFooting
sed -i 's/^settlement .*/settlement   0.06;/' constant/loading
runCase
/usr/bin/python3 validation/validate.py --run coarse || exit 1
./Allrun -chapter4 0.122 > log.chapter4 2>&1 || { tail -30 log.chapter4; exit 1; }
grep '^regression' log.chapter4
