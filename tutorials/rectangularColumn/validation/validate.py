#!/usr/bin/python3
"""rectangularColumn validation: run-out of the 3-D and 2-D collapses against Lube et al. (2005).

References (tutorials/rectangularColumn/README.md; the study's 2.3): hi = 4 cm, di = 8 cm, a = 0.5
  * study's Eq. 2-23, (d_inf - d_i)/d_i = 1.6 a for a < 1.8      -> 14.4 cm
  * Lube 2005 as quoted by Lagree, Staron & Popinet (2011): 1.2 a -> 12.8 cm
  * the study's own SPH: 3-D 13.9 cm (3.5 %), 2-D 17.5 cm (21.5 %)
Writes validation/result.txt and validation/rectangularColumn.png.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

DI, HI = 0.08, 0.04
REF = {'Eq. 2-23 (1.6a)': DI * (1 + 1.6 * HI / DI), 'Lagree 2011 (1.2a)': DI * (1 + 1.2 * HI / DI)}
STUDY = {'threeD': 0.139, 'twoD': 0.175}


def spacing(case):
    """The particle spacing [m] that setParticles recorded with the particles."""
    return sgfcase.entry(os.path.join(case, '0/uniform/lagrangian/soil/cloudProperties'), 'particleSpacing')


def front(case):
    t = sgfcase.times(case)
    c = sgfcase.read_cloud(case, t[-1][1])
    x = c['positions']
    dx = spacing(case)
    return t[-1][0], x, sgfcase.runout_front(x, dx), dx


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
    if len(sys.argv) == 3 and sys.argv[1] == '--sweep':
        sweep_plot(sys.argv[2])
        return 0
    plt = sgfcase.pyplot()
    ok = True
    fig, axs = plt.subplots(2, 1, figsize=(8, 5))
    lines = ['# case dx_mm nParticles runout_m errEq223_pct errLagree_pct wall_s']
    for ax, case in zip(axs, ['threeD', 'twoD']):
        if not os.path.isdir(os.path.join(case, '0')):
            continue
        t, x, d, dx = front(case)
        errs = {k: 100 * (d - v) / v for k, v in REF.items()}
        print('%s (dx %g mm, %d particles, t = %g s, wall %.0f s): run-out %.4f m' % (case, dx * 1e3, len(x), t, wall(case), d))
        for k, v in REF.items():
            print('    against %s %.3f m: %+.1f %%' % (k, v, errs[k]))
        print('    the study\'s SPH: %.3f m (%+.1f %% against Eq. 2-23)' % (STUDY[case], 100 * (STUDY[case] - REF['Eq. 2-23 (1.6a)']) / REF['Eq. 2-23 (1.6a)']))
        sgfcase.regression(case + '.particles', len(x))
        sgfcase.regression(case + '.runout', d)
        lines.append('%s %g %d %.4f %.2f %.2f %.1f' % (case, dx * 1e3, len(x), d, errs['Eq. 2-23 (1.6a)'], errs['Lagree 2011 (1.2a)'], wall(case)))
        ok &= abs(errs['Eq. 2-23 (1.6a)']) <= 35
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
    print('result: %s (run-out within 35 %% of Eq. 2-23 in each run)' % ('PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
