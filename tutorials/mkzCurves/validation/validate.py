#!/usr/bin/python3
"""mkzCurves validation: G/Gmax and damping of the material-point cyclic shear against the
closed-form MKZ backbone with Masing branches (docs/theory.md Eq. 7.1-7.6, Section 3.3.3).

In simple shear the octahedral form reduces to tau = G0 g / (1 + a (g/g_r)^b), g_r = c/G0
(phi = 0, shear matching). For an amplitude ga: G_sec/G0 = 1/(1 + a (ga/g_r)^b); the loop is two
Masing branches (the backbone scaled by n = 2), so xi = A/(2 pi tau_a ga) with
A = -2 * integral over [-ga, ga] of the descending branch tau_a - f2(ga - g).
Reads postProcessing/soilElementTest/0/modulusDamping.dat; writes validation/result.txt and
validation/mkzCurves.png. Fails if a point is more than 2 % off.
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

A_MKZ, B_MKZ = 1.1, 0.65


def settings():
    K, nu, c = (sgfcase.entry('system/clay', k) for k in ('K', 'nu', 'c'))
    return 3 * K * (1 - 2 * nu) / (2 * (1 + nu)), c


def closed_form(ga, G0, c):
    gr = c / G0
    f = lambda g, n: G0 * g / (1 + A_MKZ * (np.abs(g) / (n * gr)) ** B_MKZ)
    ta = f(ga, 1)
    u = np.linspace(0, 2 * ga, 20001)
    area = -2 * np.trapz(ta - f(u, 2), u)
    return ta / (G0 * ga), area / (2 * np.pi * ta * ga)


def main():
    plt = sgfcase.pyplot()
    G0, c = settings()
    path = 'postProcessing/soilElementTest/0/modulusDamping.dat'
    if not os.path.exists(path):
        print('no %s: run soilElementTest first' % path)
        return 1
    d = sgfcase.read_dat(path)
    lines = ['# gammaA G/Gmax fit err_pct damping fit err_pct']
    ok = True
    print('G0 %.4g Pa, c %.4g Pa, gamma_r = c/G0 = %.4g' % (G0, c, c / G0))
    print('gammaA     G/Gmax   closed   err      damping  closed   err')
    for ga, _, g, xi in d:
        gf, xf = closed_form(ga, G0, c)
        eg, ex = 100 * (g - gf) / gf, 100 * (xi - xf) / max(xf, 1e-12)
        print('%-10.3g %-8.4f %-8.4f %+6.2f%%  %-8.4f %-8.4f %+6.2f%%' % (ga, g, gf, eg, xi, xf, ex))
        sgfcase.regression('G/Gmax@%.3g' % ga, g)
        sgfcase.regression('damping@%.3g' % ga, xi)
        lines.append('%.6g %.6f %.6f %.3f %.6f %.6f %.3f' % (ga, g, gf, eg, xi, xf, ex))
        ok &= abs(eg) <= 2 and (abs(ex) <= 2 or abs(xi - xf) < 1e-4)
    open('validation/result.txt', 'w').write('\n'.join(lines) + '\n')
    gg = np.logspace(np.log10(d[0, 0]), np.log10(d[-1, 0]), 100)
    cf = np.array([closed_form(g, G0, c) for g in gg])
    fig, ax = plt.subplots(figsize=(6, 4))
    ax.semilogx(gg, cf[:, 0], 'k-', label='G/Gmax, MKZ closed form')
    ax.semilogx(d[:, 0], d[:, 2], 'ko', label='G/Gmax, soilElementTest')
    ax2 = ax.twinx()
    ax2.semilogx(gg, 100 * cf[:, 1], 'r-', label='damping, Masing closed form')
    ax2.semilogx(d[:, 0], 100 * d[:, 3], 'rs', label='damping, soilElementTest')
    ax.set_xlabel('shear strain amplitude')
    ax.set_ylabel('G/Gmax')
    ax2.set_ylabel('damping [%]', color='r')
    ax.set_title('mkzCurves: a = 1.1, b = 0.65, G0 = %.2g MPa, c = %.3g kPa' % (G0 / 1e6, c / 1e3), fontsize=9)
    h1, l1 = ax.get_legend_handles_labels()
    h2, l2 = ax2.get_legend_handles_labels()
    ax.legend(h1 + h2, l1 + l2, fontsize=7, loc='center left')
    fig.tight_layout()
    fig.savefig('validation/mkzCurves.png', dpi=130)
    print('result: %s (G/Gmax and damping within 2 %% of the closed form)' % ('PASS' if ok else 'FAIL'))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
