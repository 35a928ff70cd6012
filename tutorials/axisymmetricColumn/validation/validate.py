#!/usr/bin/python3
"""axisymmetricColumn validation: normalised run-out and final height against Lube et al. (2004).

Fits (Lube et al. 2004, the study's 2.4; tutorials/axisymmetricColumn/README.md), a = hi/ri:
  run-out (r_inf - ri)/ri = 1.24 a (a < 1.7);  1.6 a^(1/2) (a > 1.7)
  final height h_inf/ri   = a (a < 1.7);       0.88 a^(1/6) (1.7 < a < 10)
  regimes: a < 0.74 flat undisturbed top; 0.74 < a < 1.7 cone at the initial height; a > 1.7 the whole top flows
Usage: validate.py CASE... (each a case folder with system/column). Writes validation/result.txt, .png
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402


def runout_fit(a):
    return 1.24 * a if a < 1.7 else 1.6 * np.sqrt(a)


def height_fit(a):
    return a if a < 1.7 else 0.88 * a ** (1 / 6)


def regime(a):
    return 'flat undisturbed top' if a < 0.74 else ('cone at the initial height' if a < 1.7 else 'whole top flows')


def analyse(case):
    col = os.path.join(case, 'system/column')     # plain numbers (Allrun writes them)
    a, ri, dx = sgfcase.entry(col, 'a'), sgfcase.entry(col, 'ri') * 1e-3, sgfcase.entry(col, 'dx') * 1e-3
    hi = round(a * ri / dx) * dx
    t = sgfcase.times(case)
    c = sgfcase.read_cloud(case, t[-1][1])
    x = c['positions']
    r = np.hypot(x[:, 0], x[:, 2])
    r_inf = sgfcase.runout_front(x, dx, reach=r)
    h_inf = x[:, 1].max() + 0.5 * dx
    eps = c['epsilonP']
    flat_top = ((eps < 1e-2) & (x[:, 1] > hi - 2.5 * dx)).sum()   # undisturbed particles near the initial top
    wall = sgfcase.wall_time(os.path.join(case, 'log.sphGeoFoam'))
    return dict(a=hi / ri, n=len(x), t=t[-1][0], run=(r_inf - ri) / ri, height=h_inf / ri, flat=flat_top, wall=wall, x=x, r=r)


def sweep(path):
    """Speed against error over the spacings of Allrun -sweep: mean |error| of the run-out and of
    the final height over the ratios, against the total wall time."""
    rows = sgfcase.read_rows(path)
    table = []
    for dx in sorted({float(r[0]) for r in rows}, reverse=True):
        rr = [r for r in rows if float(r[0]) == dx]
        table.append((dx, sum(int(r[2]) for r in rr), np.mean([abs(float(r[5])) for r in rr]),
                      np.mean([abs(float(r[8])) for r in rr]), sum(float(r[10]) for r in rr)))
    print('dx_mm  particles(all ratios)  mean|run-out err|  mean|height err|  wall_s(all ratios)')
    for t in table:
        print('%-6g %-22d %-18.1f %-17.1f %.0f' % t)
    t = np.array(table)
    sgfcase.speed_error_plot([('run-out', 'o-', t[:, 4], t[:, 2], t[:, 0]),
                              ('final height', 's-', t[:, 4], t[:, 3], t[:, 0])],
                             'wall time of all ratios [s] (2 cores)', 'mean |error| against the fits [%]',
                             'axisymmetricColumn: speed against error')
    return 0


def main(cases):
    if len(cases) == 2 and cases[0] == '--sweep':
        return sweep(cases[1])
    plt = sgfcase.pyplot()
    res = sorted((analyse(c) for c in cases), key=lambda d: d['a'])
    lines = ['# a nParticles runout_norm fit err_pct height_norm fit err_pct undisturbedTopParticles wall_s regime']
    ok = True
    print('a       particles  (r-ri)/ri  fit    err     h/ri   fit    err    undisturbed-top  wall   regime (Lube 2004)')
    for d in res:
        a = d['a']
        er = 100 * (d['run'] - runout_fit(a)) / runout_fit(a)
        eh = 100 * (d['height'] - height_fit(a)) / height_fit(a)
        print('%-7.3f %-10d %-10.3f %-6.3f %+6.1f%% %-6.3f %-6.3f %+6.1f%% %-16d %-6.0f %s'
              % (a, d['n'], d['run'], runout_fit(a), er, d['height'], height_fit(a), eh, d['flat'], d['wall'], regime(a)))
        for key in ('n', 'run', 'height', 'flat'):
            sgfcase.regression('a%.3g.%s' % (a, key), d[key])
        lines.append('%.3f %d %.4f %.4f %.1f %.4f %.4f %.1f %d %.1f "%s"' % (a, d['n'], d['run'], runout_fit(a), er, d['height'], height_fit(a), eh, d['flat'], d['wall'], regime(a)))
        ok &= abs(er) <= 50 and abs(eh) <= 35
    open('validation/result.txt', 'w').write('\n'.join(lines) + '\n')
    fig, axs = plt.subplots(1, 2, figsize=(10, 4))
    aa = np.logspace(np.log10(0.2), np.log10(25), 200)
    axs[0].loglog(aa, [runout_fit(v) for v in aa], 'k-', label='Lube et al. (2004) fit')
    axs[0].loglog([d['a'] for d in res], [d['run'] for d in res], 'ro', label='SPH (quarter domain)')
    axs[0].set_xlabel('a = hi/ri'); axs[0].set_ylabel('(r_inf - ri)/ri'); axs[0].legend()
    axs[1].loglog(aa, [height_fit(v) for v in aa], 'k-', label='fit')
    axs[1].loglog([d['a'] for d in res], [d['height'] for d in res], 'ro', label='SPH')
    axs[1].set_xlabel('a = hi/ri'); axs[1].set_ylabel('h_inf/ri'); axs[1].legend()
    for ax in axs:
        ax.axvline(0.74, color='grey', ls=':'); ax.axvline(1.7, color='grey', ls=':')
    fig.suptitle('axisymmetricColumn: run-out and final height against the fits (dotted: regime limits)')
    fig.tight_layout()
    fig.savefig('validation/axisymmetricColumn.png', dpi=130)
    print('result: %s (run-out within 50 %% and final height within 35 %% of the fits)' % ('PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main(sys.argv[1:]))
