#!/usr/bin/python3
"""rectangularColumn validation: run-out of the 3-D and 2-D collapses against Lube et al. (2005).

References (tutorials/rectangularColumn/README.md; the study's 2.3): hi = 4 cm, di = 8 cm, a = 0.5
  * study's Eq. 2-23, (d_inf - d_i)/d_i = 1.6 a for a < 1.8      -> 14.4 cm
  * Lube 2005 as quoted by Lagree, Staron & Popinet (2011): 1.2 a -> 12.8 cm
  * the study's own SPH: 3-D 13.9 cm (3.5 %), 2-D 17.5 cm (21.5 %)
The study's 3.5 % and 21.5 % are errors on the total length d_inf (which includes d_i); on the
spreading (d_inf - d_i)/d_i, the quantity the fits give, the same runs are -7.8 % and +48.4 %.
Both measures are reported. The pass/fail is the regression guard of the coarse runs (GUARD).
Writes validation/result.txt and validation/rectangularColumn.png.
"""
import argparse
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

DI, HI = 0.08, 0.04
REF = {'Eq. 2-23 (1.6a)': DI * (1 + 1.6 * HI / DI), 'Lagree 2011 (1.2a)': DI * (1 + 1.2 * HI / DI)}
STUDY = {'threeD': 0.139, 'twoD': 0.175}
# Regression guards of the coarse runs (tests/regression/rectangularColumnCoarse.sh), keyed by
# (case, dx [mm], t [s]): how far this build's deposit centroid moved, along x and down [m].
# phi +- 1 deg moves the run-out by up to 3 %, not monotonically, and the centroid's shift and drop
# by 2.9-7.5 % (README, "Regression guard"); GUARD_TOL is below that.
GUARD = {('threeD', 4.0, 0.4): (0.0027867, 0.0025644), ('twoD', 2.0, 0.4): (0.0055478, 0.0039693)}
GUARD_TOL = 0.02


def errors(d):
    """Errors [%] of the run-out d against each fit: on d_inf and on the spreading (d_inf - d_i)/d_i."""
    return {k: (100 * (d - v) / v, 100 * ((d - DI) - (v - DI)) / (v - DI)) for k, v in REF.items()}


def spacing(case):
    """The particle spacing [m] that setParticles recorded with the particles."""
    return sgfcase.entry(os.path.join(case, '0/uniform/lagrangian/soil/cloudProperties'), 'particleSpacing')


def front(case):
    t = sgfcase.times(case)
    c = sgfcase.read_cloud(case, t[-1][1])
    x = c['positions']
    dx = spacing(case)
    return t[-1][0], x, sgfcase.runout_front(x, dx), dx


def centroid_shift(case, x):
    """How far the deposit's centroid moved from the column's: along x and down [m]."""
    t = sgfcase.times(case)
    x0 = sgfcase.read_cloud(case, t[0][1])['positions']
    return x[:, 0].mean() - x0[:, 0].mean(), x0[:, 1].mean() - x[:, 1].mean()


def wall(case):
    return sgfcase.wall_time(os.path.join(case, 'log.sphGeoFoam'))


def sweep_plot(path):
    """Error against wall time of each resolution (Allrun -sweep)."""
    rows = sgfcase.read_rows(path)
    series = []
    for case, mk in [('threeD', 'o-'), ('twoD', 's-')]:
        r = np.array([[float(v) for v in row[1:]] for row in rows if row[0] == case])
        if len(r):
            series.append((case, mk, r[:, 5], np.abs(r[:, 3]), r[:, 0]))
    sgfcase.speed_error_plot(series, 'wall time [s] (2 cores)', '|run-out error| vs Eq. 2-23 [%]',
                             'rectangularColumn: speed against error')
    print(open(path).read())


def main():
    parser = argparse.ArgumentParser(description='rectangularColumn validation (run in the tutorial folder: '
                                     'threeD/ and twoD/ hold the runs)')
    parser.add_argument('--sweep', metavar='FILE', help='draw validation/speedError.png from a sweep table')
    parser.add_argument('--no-guard', action='store_true',
                        help='a variant of the case (Allrun -sensitivity): report only, no regression guard')
    args = parser.parse_args()
    if args.sweep:
        sweep_plot(args.sweep)
        return 0
    use_guard = not args.no_guard
    plt = sgfcase.pyplot()
    ok = True
    fig, axs = plt.subplots(2, 1, figsize=(8, 5))
    lines = ['# case dx_mm nParticles runout_m errEq223_pct errLagree_pct wall_s spreadErrEq223_pct spreadErrLagree_pct']
    for ax, case in zip(axs, ['threeD', 'twoD']):
        if not os.path.isdir(os.path.join(case, '0')):
            continue
        t, x, d, dx = front(case)
        errs = errors(d)
        print('%s (dx %g mm, %d particles, t = %g s, wall %.0f s): run-out %.4f m, spreading (d - di)/di %.3f'
              % (case, dx * 1e3, len(x), t, wall(case), d, (d - DI) / DI))
        for k, v in REF.items():
            print('    against %s %.3f m: %+.1f %% on d_inf, %+.1f %% on the spreading' % (k, v, *errs[k]))
        st = errors(STUDY[case])['Eq. 2-23 (1.6a)']
        print('    the study\'s SPH: %.3f m (against Eq. 2-23 %+.1f %% on d_inf, %+.1f %% on the spreading)'
              % (STUDY[case], *st))
        sgfcase.regression(case + '.particles', len(x))
        sgfcase.regression(case + '.runout', d)
        lines.append('%s %g %d %.4f %.2f %.2f %.1f %.2f %.2f' % (
            case, dx * 1e3, len(x), d, errs['Eq. 2-23 (1.6a)'][0], errs['Lagree 2011 (1.2a)'][0], wall(case),
            errs['Eq. 2-23 (1.6a)'][1], errs['Lagree 2011 (1.2a)'][1]))
        sx, sy = centroid_shift(case, x)
        print('    the centroid moved %.5f m along x and %.5f m down' % (sx, sy))
        sgfcase.regression(case + '.centroidShiftX', sx)
        sgfcase.regression(case + '.centroidDrop', sy)
        want = GUARD.get((case, round(dx * 1e3, 3), round(t, 3)))
        for label, value, w in ((case + ' centroid shift x [m]', sx, want and want[0]),
                                (case + ' centroid drop [m]', sy, want and want[1])):
            if want is not None and use_guard:
                passed, line = sgfcase.guard(label, value, w, GUARD_TOL)
                print('    ' + line)
                ok &= passed
        if case == 'threeD':
            ax.scatter(x[:, 0], x[:, 1], s=2, c=x[:, 2], cmap='viridis')   # coloured by distance from the side wall
        else:
            ax.scatter(x[:, 0], x[:, 1], s=2, c='k')
        for (k, v), col in zip(REF.items(), ['r', 'm']):
            ax.axvline(v, color=col, ls=':', label='%s %.3f m' % (k, v))
        ax.axvline(d, color='k', label='SPH %.3f m' % d)
        ax.plot([0, DI, DI], [HI, HI, 0], 'k--', lw=0.8)
        ax.set_aspect('equal'); ax.set_xlim(-0.005, 0.2); ax.set_ylim(-0.002, 0.045)
        ax.set_title('%s: final deposit (side view)' % case, fontsize=9)
        ax.legend(fontsize=7)
    axs[-1].set_xlabel('x [m]')
    fig.tight_layout()
    fig.savefig('validation/rectangularColumn.png', dpi=130)
    open('validation/result.txt', 'w').write('\n'.join(lines) + '\n')
    print('result: %s (the errors above are reported; the pass/fail is the regression guards)' % ('PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
