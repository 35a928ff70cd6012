#!/usr/bin/python3
"""granularColumn2D validation: runout, deposit height and the undisturbed zone against the references.

References (tutorials/granularColumn2D/README.md; the study's App. A, 2.3):
  * Lube et al. (2005) as the study's Eq. 2-23: (d_inf - d_i)/d_i = 1.6 a for a < 1.8  -> 0.360 m for a = 0.5
  * Lube et al. (2005) as quoted by Lagree, Staron & Popinet (2011): 1.2 a          -> 0.320 m
  * an undisturbed region (epsilonP = 0) stays at the initial height when a < 1.8 (Lube 2005; Bui 2008)
Two run-outs are measured: the tip of the continuous deposit (as the study does; a sheet a few
particles thick whose length grows as the spacing shrinks) and the toe, where the deposit is
still 10 % of the initial height thick (the same at every spacing to 2 %; README).
The run-out errors against the fits are reported, whatever they are; the study compares this
column with the experiment of Bui et al. (2008) (the final profile and the undisturbed zone), whose
numbers are not available to us (README), and applies the fits only to the sand columns. The
pass/fail is (1) the study's qualitative claim, an undisturbed zone at the initial height, and
(2) on the coarse run the regression guard (GUARD): the deposit's centroid and toe within
GUARD_TOL of this build's, a tolerance that phi +- 1 deg breaks (README, "Regression guard").
Writes validation/result.txt (one line) and validation/granularColumn2D.png.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

L0, H0 = 0.200, 0.100
A = H0 / L0
REF = {'Eq. 2-23 (1.6a)': L0 * (1 + 1.6 * A), 'Lagree 2011 (1.2a)': L0 * (1 + 1.2 * A)}
TOE_FRACTION = 0.10      # the toe: the furthest point of the deposit at least 10 % of H0 thick
# Regression guards, keyed by (dx [mm], t [s]) (tests/regression/granularColumn2DCoarse.sh)
GUARD = {(5.0, 0.7): {'centroid': 0.132660, 'toe': 0.412076}}
GUARD_TOL = 0.01
EPS_UNDISTURBED = 1e-2   # accumulated plastic strain below 1 % counts as undisturbed (the release wave
                         # leaves ~1e-3 in the static wedge; the sheared band is > 0.1)


def analyse(dx_mm):
    t = sgfcase.times('.')
    c = sgfcase.read_cloud('.', t[-1][1])
    x = c['positions']
    eps = c['epsilonP']
    dx = dx_mm * 1e-3
    # front of the continuous deposit: the furthest particle with at least two others within
    # 1.5 dx, neighbours counted in the plane (sgfcase.runout_front)
    front = sgfcase.runout_front(x[:, :2], dx)
    front_any = x[:, 0].max() + 0.5 * dx
    # the toe: the furthest particle whose top (y + dx/2) is at least TOE_FRACTION H0 above the floor
    toe = {f: x[x[:, 1] + 0.5 * dx >= f * H0, 0].max() + 0.5 * dx for f in (0.05, TOE_FRACTION)}
    height = x[:, 1].max() + 0.5 * dx
    und = eps < EPS_UNDISTURBED
    und_top = x[und, 1].max() + 0.5 * dx if und.any() else 0.0
    und_right = x[und & (x[:, 1] > H0 - 2 * dx), 0].max() if (und & (x[:, 1] > H0 - 2 * dx)).any() else 0.0
    # the undisturbed wedge's edge: its furthest particle (+ dx/2) on the floor row and at y = 3 cm
    def und_edge(sel):
        return x[und & sel, 0].max() + 0.5 * dx if (und & sel).any() else 0.0
    und_floor = und_edge(x[:, 1] < 1.5 * dx)
    und_3cm = und_edge(abs(x[:, 1] - 0.03) < 0.75 * dx)
    res = dict(time=t[-1][0], n=len(x), centroid=x[:, 0].mean(), front=front, front_any=front_any, toe=toe[TOE_FRACTION], toe5=toe[0.05], height=height, und_frac=und.mean(),
               und_top=und_top, und_right=und_right, und_floor=und_floor, und_3cm=und_3cm, wall=sgfcase.wall_time())
    return c, res


def plot(c, res, dx_mm, png):
    plt = sgfcase.pyplot()
    x = c['positions']
    eps = c['epsilonP']
    fig, ax = plt.subplots(figsize=(9, 3.6))
    sc = ax.scatter(x[:, 0], x[:, 1], c=np.clip(eps, 0, 0.5), s=4, cmap='viridis')
    ax.scatter(x[eps < EPS_UNDISTURBED, 0], x[eps < EPS_UNDISTURBED, 1], s=4, c='navy', label='undisturbed (epsilonP < %g)' % EPS_UNDISTURBED)
    ax.plot([0, L0, L0], [H0, H0, 0], 'k--', lw=1, label='initial column')
    for (name, d), col in zip(REF.items(), ['r', 'm']):
        ax.axvline(d, color=col, ls=':', label='runout %s: %.3f m' % (name, d))
    ax.axvline(res['front'], color='k', lw=1, label='SPH tip of the deposit %.3f m' % res['front'])
    ax.axvline(res['toe'], color='k', ls='--', lw=1, label='SPH toe (%.0f %% of H0 thick) %.3f m' % (100 * TOE_FRACTION, res['toe']))
    ax.set_aspect('equal')
    ax.set_xlim(-0.01, max(0.42, res['front'] + 0.02))
    ax.set_ylim(-0.005, 0.115)
    ax.set_xlabel('x [m]')
    ax.set_ylabel('y [m]')
    ax.set_title('granularColumn2D, dx = %g mm, t = %g s: final deposit coloured by epsilonP' % (dx_mm, res['time']))
    fig.colorbar(sc, ax=ax, label='epsilonP', fraction=0.03)
    ax.legend(fontsize=7, loc='upper right')
    fig.tight_layout()
    fig.savefig(png, dpi=130)


def sweep_plot(path):
    plt = sgfcase.pyplot()
    rows = sgfcase.read_dat(path)
    fig, ax = plt.subplots(figsize=(5, 3.5))
    ref = REF['Eq. 2-23 (1.6a)']
    ax.plot(rows[:, 5], 100 * (rows[:, 2] - ref) / ref, 'o-', label='tip of the deposit')
    if rows.shape[1] > 8:
        ax.plot(rows[:, 5], 100 * (rows[:, 8] - ref) / ref, 's-', label='toe (%.0f %% of H0 thick)' % (100 * TOE_FRACTION))
    for r in rows:
        ax.annotate('dx %g mm' % r[0], (r[5], 100 * (r[2] - ref) / ref), fontsize=8)
    ax.axhline(0, color='k', lw=0.5)
    ax.set_xscale('log')
    ax.set_xlabel('wall time [s] (2 cores)')
    ax.set_ylabel('run-out error vs Eq. 2-23 [%]')
    ax.legend(fontsize=8)
    ax.set_title('granularColumn2D: speed against error')
    fig.tight_layout()
    fig.savefig('validation/speedError.png', dpi=130)
    print(open(path).read())


def main():
    ap = argparse.ArgumentParser()
    ap.add_argument('--dx', type=float, default=2.5, help='particle spacing [mm]')
    ap.add_argument('--sweep', help='plot a sweep file instead')
    a = ap.parse_args()
    if a.sweep:
        sweep_plot(a.sweep)
        return 0
    c, r = analyse(a.dx)
    print('granularColumn2D at t = %g s, dx = %g mm, %d particles, wall time %.1f s' % (r['time'], a.dx, r['n'], r['wall']))
    for name, d in REF.items():
        print('  runout (tip of the deposit) %.4f m against %s %.4f m: error %+.1f %%' % (r['front'], name, d, 100 * (r['front'] - d) / d))
    for name, d in REF.items():
        print('  runout (toe, %.0f %% of H0 thick) %.4f m against %s %.4f m: error %+.1f %%'
              % (100 * TOE_FRACTION, r['toe'], name, d, 100 * (r['toe'] - d) / d))
    print('  (toe at 5 %% of H0: %.4f m)' % r['toe5'])
    print('  (furthest single particle: %.4f m)' % r['front_any'])
    print('  deposit height %.4f m (initial %.3f m), centroid x %.5f m (initial %.3f m)' % (r['height'], H0, r['centroid'], 0.5 * L0))
    print('  undisturbed zone (epsilonP < %g): %.1f %% of the particles, top at %.4f m (initial height %.3f m),'
          ' reaching x = %.4f m along the top' % (EPS_UNDISTURBED, 100 * r['und_frac'], r['und_top'], H0, r['und_right']))
    print('  its edge meets the floor at x = %.4f m and y = 3 cm at x = %.4f m' % (r['und_floor'], r['und_3cm']))
    for key in ('n', 'centroid', 'front', 'toe', 'toe5', 'front_any', 'height', 'und_frac', 'und_top', 'und_right'):
        sgfcase.regression(key, r[key])
    ref = REF['Eq. 2-23 (1.6a)']
    with open('validation/result.txt', 'w') as f:
        f.write('# dx_mm nParticles runout_m errEq223_pct errLagree_pct wall_s undisturbedFraction undisturbedTop_m'
                ' toe_m toeErrEq223_pct toe5_m centroid_m height_m\n')
        f.write('%g %d %.5f %.2f %.2f %.2f %.4f %.5f %.5f %.2f %.5f %.5f %.5f\n' % (
            a.dx, r['n'], r['front'], 100 * (r['front'] - ref) / ref,
            100 * (r['front'] - REF['Lagree 2011 (1.2a)']) / REF['Lagree 2011 (1.2a)'], r['wall'], r['und_frac'], r['und_top'],
            r['toe'], 100 * (r['toe'] - ref) / ref, r['toe5'], r['centroid'], r['height']))
    plot(c, r, a.dx, 'validation/granularColumn2D.png')
    # the undisturbed zone reaches the initial height within 2.5 dx, or 5 % of H0 at fine spacings:
    # below 1.25 mm the top 3 mm next to the left wall yield (epsilonP 0.3-0.6) while moving less
    # than 1 mm (README); the deposit itself keeps the initial height within 2.5 dx
    und_tol = max(2.5e-3 * a.dx, 0.05 * H0)
    ok = r['und_frac'] > 0.05 and r['und_top'] >= H0 - und_tol and r['height'] >= H0 - 2.5e-3 * a.dx
    print('  undisturbed zone reaching the initial height within %.1f mm and the deposit keeping it within 2.5 dx: %s'
          % (1e3 * und_tol, 'PASS' if ok else 'FAIL'))
    g = GUARD.get((a.dx, round(r['time'], 3)))
    for key in ('centroid', 'toe') if g else ():
        passed, line = sgfcase.guard(key + ' [m]', r[key], g[key], GUARD_TOL)
        print('  ' + line)
        ok &= passed
    print('  result: %s%s' % ('PASS' if ok else 'FAIL', '' if g else ' (no regression guard for this spacing and time)'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
