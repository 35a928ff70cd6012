#!/usr/bin/python3
"""newmarkKobe validation: the Port Island record processed, its measures and spectrum, and the
Newmark rigid-block displacement against the yield acceleration (docs/theory.md §12).

Two things, reported apart:
  error against references
    - the rigid block: an independent implementation of SLAMMER's rigorous rigid-block rule
      (docs/theory.md Eq. 12.1-12.3, written here from the equations) run on the processed
      acceleration that motionInfo wrote; every ky, both directions (to 1e-4 of D: the tables
      carry 9-10 digits). The newmark utility itself is checked against SLAMMER 1.1's own results
      by tests/regression/newmarkSlammer.sh.
    - the practitioner's empirical reference: Jibson (2007), Eq. 6,
          log10 D = 0.215 + log10[(1 - ky/PGA)^2.341 (ky/PGA)^-1.438] +- 0.510   (D in cm),
      and his Arias-intensity model (Eq. 9), log10 D = 2.401 log10 Ia - 3.481 log10 ky - 3.230
      +- 0.656 (Ia in m/s), reported as the ratios D / D_Jibson: one record against regressions
      over 2270 records, whose sigma is a factor 3.2 and 4.5; a check of plausibility, not of
      the code.
    - the processing: the drift left at the end (|v_end| below 1 % of PGV), and Tm from numpy's FFT.
  regression guard: D at ky 0.05, 0.1 and 0.2 g, both directions, PGA, PGV and Tm of the processed
    records against the values below. The computation is deterministic (no threads, no
    resolution): the spread between runs is zero, so the tolerance is 0.1 %, above the tables'
    printing precision; any change in processing or in the block fails it.

Reads postProcessing/{motionInfo,responseSpectrum,newmark}; writes validation/result.txt and
validation/newmarkKobe.png (for 'raw': result_raw.txt, newmarkKobe_raw.png).
Usage: validate.py [processed|raw]
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

G = 9.80665
COMPONENTS = ('H1', 'H2')
GUARD = {  # processed records: measured with ./Allrun (see README)
    'H1': {'PGA': 0.2749156623, 'PGV': 0.496362714, 'Tm': 1.153645359,
           0.05: (49.4875592, 63.5916782), 0.1: (13.4621236, 22.5729215), 0.2: (0.72860256, 1.08222131)},
    'H2': {'PGA': 0.3032935345, 'PGV': 0.3859836391, 'Tm': 0.9899297033,
           0.05: (38.9531419, 32.4435435), 0.1: (15.1937242, 6.85608855), 0.2: (1.57001063, 0.0)},
}
GUARD_TOL = 1e-3


def measures(path):
    out = {}
    for line in open(path):
        if line.strip() and not line.startswith('//'):
            k, v = line.split(';')[0].split()
            out[k] = float(v)
    return out


def rigid_block(a_g, dt, ky, skip_zero):
    """SLAMMER's rigorous rigid block (Eq. 12.1-12.3): relative velocity and displacement [cm]."""
    a = a_g * G * 100.0   # cm/s^2
    yield_acc = ky * G * 100.0
    v = u = y_prev = 0.0
    for ak in a:
        if skip_zero and ak == 0.0:
            continue
        y = ak - yield_acc if (v > 1e-15 or ak > yield_acc) else 0.0
        v_new = v + 0.5 * dt * (y + y_prev)
        if v_new <= 1e-15:
            v_new, y = 0.0, 0.0
        u += 0.5 * dt * (v_new + v)
        v, y_prev = v_new, y
    return u


def jibson2007(ky, pga):
    r = ky / pga
    return np.where((r > 0) & (r < 1), 10 ** (0.215 + 2.341 * np.log10(np.clip(1 - r, 1e-12, None))
                                            - 1.438 * np.log10(r)), np.nan)


def jibson2007_arias(ky, arias):
    return 10 ** (2.401 * np.log10(arias) - 3.481 * np.log10(ky) - 3.230)


def main():
    kind = sys.argv[1] if len(sys.argv) > 1 else 'processed'
    plt = sgfcase.pyplot()
    lines, ok = [], True
    fig, ax = plt.subplots(2, 2, figsize=(12, 8.5))
    for c, colour in zip(COMPONENTS, ('C0', 'C3')):
        name = 'RSN1114_KOBE_%s_%s' % (c, kind)
        hist = sgfcase.read_dat('postProcessing/motionInfo/%s.dat' % name)
        m = measures('postProcessing/motionInfo/%s.measures' % name)
        t, a, v, d = hist.T
        dt = t[1] - t[0]
        raw = None
        if kind == 'processed' and os.path.exists('postProcessing/motionInfo/RSN1114_KOBE_%s_raw.dat' % c):
            raw = sgfcase.read_dat('postProcessing/motionInfo/RSN1114_KOBE_%s_raw.dat' % c)
        # (a) acceleration, (b) displacement histories
        ax[0][0].plot(t, a + (0 if c == 'H1' else -0.8), colour, lw=0.6, label='%s %s' % (c, kind))
        ax[0][1].plot(t, 100 * d, colour, lw=1.0, label='%s %s' % (c, kind))
        if raw is not None:
            ax[0][1].plot(raw[:, 0], 100 * raw[:, 3], colour, lw=0.8, ls=':', label='%s as recorded' % c)
        # processing: drift and Tm by numpy
        drift = abs(m['velocityAtEnd']) / m['PGV']
        C = np.abs(np.fft.rfft(a)); f = np.fft.rfftfreq(len(a), dt); band = (f >= 0.25) & (f <= 20)
        tm = np.sum(C[band] ** 2 / f[band]) / np.sum(C[band] ** 2)
        good = drift < 0.01 and abs(tm - m['Tm']) <= 1e-6 * tm
        ok &= good
        lines.append('%s %s: PGA %.4f g, PGV %.4f m/s, PGD %.4f m, Ia %.3f m/s, D5-95 %.2f s, Tm %.3f s '
                     '(numpy %.3f); drift at the end %.3g %% of PGV  %s'
                     % (c, kind, m['PGA'], m['PGV'], m['PGD'], m['AriasIntensity'], m['D5_95'], m['Tm'], tm,
                        100 * drift, 'ok' if good else 'FAIL'))
        # (c) spectra
        s = sgfcase.read_dat('postProcessing/responseSpectrum/%s.dat' % name)
        ax[1][0].plot(s[:, 0], s[:, 3], colour, lw=1.2, label='%s %s' % (c, kind))
        rawSpec = 'postProcessing/responseSpectrum/RSN1114_KOBE_%s_raw.dat' % c
        if kind == 'processed' and os.path.exists(rawSpec):
            r = sgfcase.read_dat(rawSpec)
            ax[1][0].plot(r[:, 0], r[:, 3], colour, lw=0.8, ls=':', label='%s as recorded' % c)
        k = int(np.argmax(s[:, 3]))
        lines.append('%s %s: 5 %% spectrum peak PSA %.3f g at %.2f s' % (c, kind, s[k, 3], s[k, 0]))
        # (d) displacement against ky, and the references
        tab = sgfcase.read_dat('postProcessing/newmark/%s_displacement.dat' % name)
        worst = 0.0
        for ky, dn, di in tab:
            for ours, sign, skip in ((dn, 1, True), (di, -1, False)):
                ref = rigid_block(sign * a, dt, ky, skip)
                worst = max(worst, abs(ours - ref) / max(abs(ref), 1e-3))
        good = worst <= 1e-4
        ok &= good
        lines.append('%s %s: newmark against the independent rigid block, %d ky x 2 directions: largest error '
                     '%.2e of D  %s' % (c, kind, len(tab), worst, 'ok' if good else 'FAIL'))
        ref = jibson2007(tab[:, 0], m['PGA'])
        for ky, dn, di, dj in zip(tab[:, 0], tab[:, 1], tab[:, 2], ref):
            if ky in (0.05, 0.1, 0.2):
                da = jibson2007_arias(ky, m['AriasIntensity'])
                lines.append('    ky %.2f g (ky/PGA %.2f): normal %.3f cm, inverse %.3f cm; Jibson (2007) median %.3f cm '
                             '(ratios %.2f, %.2f), with Ia %.3f cm (ratios %.2f, %.2f)'
                             % (ky, ky / m['PGA'], dn, di, dj, dn / dj, di / dj, da, dn / da, di / da))
        pos = tab[:, 1] > 0
        ax[1][1].semilogy(tab[pos, 0], tab[pos, 1], colour + 'o-', ms=4, label='%s normal' % c)
        pos = tab[:, 2] > 0
        ax[1][1].semilogy(tab[pos, 0], tab[pos, 2], colour + 's--', ms=4, mfc='none', label='%s inverse' % c)
        ky = np.linspace(0.01, 0.98 * m['PGA'], 100)
        dj = jibson2007(ky, m['PGA'])
        ax[1][1].semilogy(ky, dj, colour, lw=0.8, alpha=0.6, label='Jibson (2007) median, PGA %.3f g' % m['PGA'])
        ax[1][1].fill_between(ky, dj / 10 ** 0.51, dj * 10 ** 0.51, color=colour, alpha=0.08)
        # the regression guard (processed records only)
        if kind == 'processed':
            guard = GUARD[c]
            for key in ('PGA', 'PGV', 'Tm'):
                err = abs(m[key] / guard[key] - 1)
                ok &= err <= GUARD_TOL
                lines.append('    guard %s %s %.10g (stored %.10g) %s' % (c, key, m[key], guard[key],
                                                                     'ok' if err <= GUARD_TOL else 'FAIL'))
                sgfcase.regression('%s_%s' % (c, key), m[key])
            for ky in (0.05, 0.1, 0.2):
                row = tab[np.isclose(tab[:, 0], ky)][0]
                for j, direction in ((1, 'normal'), (2, 'inverse')):
                    stored = guard[ky][j - 1]
                    sgfcase.regression('%s_D_ky%g_%s' % (c, ky, direction), row[j])
                    err = abs(row[j] - stored) / max(stored, 1e-3)
                    ok &= err <= GUARD_TOL
                    lines.append('    guard %s D(ky %.2f) %s %.6g cm (stored %.6g) %s'
                                 % (c, ky, direction, row[j], stored, 'ok' if err <= GUARD_TOL else 'FAIL'))
    ax[0][0].set(xlabel='time [s]', ylabel='acceleration [g] (H2 shifted by -0.8)',
                 title='(a) Port Island, %s' % kind)
    ax[0][1].set(xlabel='time [s]', ylabel='ground displacement [cm]', title='(b) displacement')
    ax[1][0].set(xlabel='period [s]', ylabel='PSA [g]', title='(c) 5 % damped response spectrum')
    ax[1][1].set(xlabel='yield acceleration ky [g]', ylabel='Newmark displacement [cm]',
                 title='(d) rigid block: displacement against ky', ylim=(1e-2, 1e3))
    for a_ in ax.flat:
        a_.grid(alpha=0.3)
        a_.legend(fontsize=7)
    fig.tight_layout()
    tail = '' if kind == 'processed' else '_' + kind
    fig.savefig('validation/newmarkKobe%s.png' % tail)
    lines.append('overall: %s' % ('PASS' if ok else 'FAIL'))
    open('validation/result%s.txt' % tail, 'w').write('\n'.join(lines) + '\n')
    print('\n'.join(lines))
    print('Wrote validation/newmarkKobe%s.png and validation/result%s.txt' % (tail, tail))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
