#!/usr/bin/python3
"""Write system/shearing for one SPH simple-shear run (tutorials/mkzCurves/simpleShear):

    ./shearing.py --dx 0.005 --gamma 1e-3 [--H 0.05] [--period 5] [--cycles 2] > system/shearing

The top plate's displacement is u(t) = gamma H sin(2 pi t / T): it goes to +gamma H in a quarter
period and then makes `cycles` full cycles, the strain path of the material-point test
(soilElementTest cyclicSimpleShear: 0 -> +ga, then cycles of +ga -> -ga -> +ga). The velocity
history is tabulated at 64 points a cycle (piecewise linear between them). The width of the
periodic box is 8 spacings, at least 0.04 m."""
import argparse

import numpy as np

ap = argparse.ArgumentParser()
ap.add_argument('--dx', type=float, required=True)
ap.add_argument('--gamma', type=float, required=True)
ap.add_argument('--H', type=float, default=0.05)
ap.add_argument('--period', type=float, default=5.0)
ap.add_argument('--cycles', type=int, default=2)
ap.add_argument('--alpha', type=float, default=0.1, help='artificial viscosity alpha')
a = ap.parse_args()
P = max(0.04, 8 * a.dx)
T = a.period
t = np.linspace(0, (a.cycles + 0.25) * T, int(64 * (a.cycles + 0.25)) + 1)
v = a.gamma * a.H * 2 * np.pi / T * np.cos(2 * np.pi * t / T)
print('// written by validation/shearing.py: %s' % ' '.join('--%s %s' % kv for kv in vars(a).items()))
print('dx        %g;' % a.dx)
print('H         %g;' % a.H)
print('P         %g;            // periodic width: 8 spacings, at least 0.04 m' % P)
print('gammaA    %g;' % a.gamma)
print('period    %g;' % T)
print('cycles    %d;' % a.cycles)
print('alphaAV   %g;' % a.alpha)
print('endTime   %.10g;' % t[-1])
print('topVelocity table')
print('(')
for ti, vi in zip(t, v):
    print('    (%.10g (%.10g 0 0))' % (ti, vi))
print(');')
