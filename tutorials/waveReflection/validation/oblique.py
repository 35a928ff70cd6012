#!/usr/bin/python3
"""waveReflection -oblique: the energy a quiet bottom sends back from a P or S beam at 0, 30 and 60 degrees
from its normal (docs/theory.md §8.5), against Lysmer & Kuhlemeyer's plane-wave value (lysmerKuhlemeyer.py).

Each angle and spacing has two runs from the same beam (obliqueBeam.py).
- quiet: a box whose bottom, at y = 0, is quiet.
- reference: the same box extended downwards by D, so that its bottom sends nothing back above y = 0
  within the window.
Both have the same lattice, and their other sides are the same quiet ones. So the difference of their
fields above y = 0 at the measurement time t_m is what the bottom of the quiet run sent back, and
nothing else:
  E_ref = sum over the quiet run's particles of m (|dv|^2/2 + w(dsigma)/rho),  with
          w(s) = s_dev : s_dev / (4 G) + p^2 / (2 K)   (the elastic energy of a stress, plane strain),
  E_arr = the reference run's energy below y = 0 at t_m: what reached the bottom,
  R     = E_ref / E_arr.
Dividing by E_arr rather than by the beam's energy at t = 0 removes what the artificial viscosity took
on the way down; E_arr / E_inc is reported. The plane-wave value is given at the beam's angle. It is also
given averaged over the beam's angular spectrum, |F(k)|^2 of its profile, which is spread by about
+-7 degrees for a 1 m beam of 0.19 m waves.
Regression guard: R at dx = 20 mm against the values below. The runs are deterministic, so the tolerance
is 1 % of R, which a change in the boundary or the SPH sums fails.

Writes validation/result_oblique.txt and validation/oblique.png.   Usage: oblique.py RUNS_FOLDER
"""
import glob
import os
import re
import sys

import numpy as np
from scipy.spatial import cKDTree

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import lysmerKuhlemeyer as lk  # noqa: E402
import obliqueBeam as beam  # noqa: E402
from obliqueBeam import K, G, SPEED, sgfcase  # noqa: E402

GUARD = {('P', 0): 1.2159e-01, ('P', 30): 8.2445e-02, ('P', 60): 9.0025e-02,     # (wave, angle): R at
         ('S', 0): 1.4672e-01, ('S', 30): 1.0321e-01, ('S', 60): 1.7644e-01}     # dx = 20 mm (README)
GUARD_TOL = 0.01


def energy(cloud, U, sigma):
    """Per particle: kinetic + elastic energy of the velocity U and stress sigma (xx xy xz yy yz zz)."""
    xx, xy, xz, yy, yz, zz = sigma.T
    p = (xx + yy + zz) / 3
    dev2 = (xx - p) ** 2 + (yy - p) ** 2 + (zz - p) ** 2 + 2 * (xy ** 2 + xz ** 2 + yz ** 2)
    m = cloud['mass']
    return 0.5 * m * np.sum(U ** 2, axis=1) + m / cloud['rho'] * (dev2 / (4 * G) + p ** 2 / (2 * K))


def beam_average(wave, angle, sigma, width):
    """Lysmer-Kuhlemeyer's R weighted by the beam's angular spectrum (the profile is r(s) T(q))."""
    n = 4096
    s = np.linspace(-40 * sigma, 40 * sigma, n, endpoint=False)
    q = np.linspace(-8 * width, 8 * width, n, endpoint=False)
    r = (1 - 2 * (s / sigma) ** 2) * np.exp(-(s / sigma) ** 2)
    quarter = 0.25 * width
    t = np.where(np.abs(q) <= quarter, 1.0,
                 0.5 * (1 + np.cos(np.pi * np.clip((np.abs(q) - quarter) / quarter, 0, 1))))
    ks = 2 * np.pi * np.fft.rfftfreq(n, s[1] - s[0])
    kq = 2 * np.pi * np.fft.fftfreq(n, q[1] - q[0])
    ps, pq = np.abs(np.fft.rfft(r)) ** 2, np.abs(np.fft.fft(t)) ** 2
    keep_s, keep_q = ps > 1e-8 * ps.max(), pq > 1e-8 * pq.max()
    KS, KQ = np.meshgrid(ks[keep_s], kq[keep_q], indexing='ij')
    weight = np.outer(ps[keep_s], pq[keep_q])
    offsets = np.degrees(np.arctan2(KQ, KS))
    grid = np.linspace(-89.9, 89.9, 3597)      # R as a function of the angle, interpolated
    table = np.array([lk.total(wave, abs(a), SPEED['P'], SPEED['S']) for a in grid])
    return float(np.sum(weight * np.interp(np.clip(angle + offsets, -89.9, 89.9), grid, table)) / weight.sum())


def last_time(run):
    found = sgfcase.times(run)
    if len(found) < 2:
        raise SystemExit('%s: no time written after 0 (did sphGeoFoam finish?)' % run)
    return found[-1][1]


def measure(quiet, reference):
    q0 = sgfcase.read_cloud(quiet, '0')
    e_inc = energy(q0, q0['U'], q0['sigma']).sum()
    cq, cr = sgfcase.read_cloud(quiet, last_time(quiet)), sgfcase.read_cloud(reference, last_time(reference))
    below = cr['positions'][:, 1] < 0
    e_arr = energy(cr, cr['U'], cr['sigma'])[below].sum()
    dist, match = cKDTree(cr['positions'][:, :2]).query(cq['positions'][:, :2])
    dx = sgfcase.entry(os.path.join(quiet, 'system', 'box'), 'dx')
    if dist.max() > 0.1 * dx:
        raise SystemExit('%s and %s: lattices differ (%.3g m apart)' % (quiet, reference, dist.max()))
    dU = cq['U'] - cr['U'][match]
    e_ref = energy(cq, dU, cq['sigma'] - cr['sigma'][match]).sum()
    return {'R': e_ref / e_arr, 'arrived': e_arr / e_inc, 'n': len(cq['mass']),
            'x': cq['positions'][:, :2], 'dv': np.linalg.norm(dU, axis=1)}


def main():
    runs = sys.argv[1] if len(sys.argv) > 1 else 'runs'
    rows = []
    for quiet in sorted(glob.glob(os.path.join(runs, 'oblique-*-quiet-dx*'))):
        wave, angle, dx = re.match(r'.*/oblique-([PS])(\d+)-quiet-dx([0-9.e-]+)$', quiet).groups()
        reference = quiet.replace('-quiet-', '-reference-')
        if not os.path.isdir(reference):
            continue
        p = beam.parameters(quiet)
        m = measure(quiet, reference)
        m.update(wave=wave, angle=int(angle), dx=float(dx), sigma=p['sigma'], width=p['width'],
                 cost=(sgfcase.cpu_seconds(quiet), sgfcase.cpu_seconds(reference)))
        rows.append(m)
    if not rows:
        print('no oblique runs under %s: run ./Allrun -oblique first' % runs)
        return 1
    rows.sort(key=lambda r: (r['wave'], r['angle'], -r['dx']))
    lines = ['# waveReflection -oblique: reflected energy R = E_ref / E_arr of a beam on a quiet bottom',
             '# R_LK: Lysmer-Kuhlemeyer for a plane wave at the angle; beam: averaged over the beam\'s '
             'angular spectrum',
             '# wave angle dx[m] particles R R_LK R_LK(beam) E_arr/E_inc cost_quiet[s] cost_reference[s]']
    ok = True
    for r in rows:
        r['lk'] = lk.total(r['wave'], r['angle'], SPEED['P'], SPEED['S'])
        r['lk_beam'] = beam_average(r['wave'], r['angle'], r['sigma'], r['width'])
        lines.append('%s %d %g %d %.4e %.4e %.4e %.4f %.2f %.2f' % (
            r['wave'], r['angle'], r['dx'], r['n'], r['R'], r['lk'], r['lk_beam'], r['arrived'], *r['cost']))
        guard = GUARD.get((r['wave'], r['angle'])) if abs(r['dx'] - 0.02) < 1e-9 else None
        if guard is not None:
            passed = abs(r['R'] - guard) <= GUARD_TOL * guard
            ok &= passed
            lines.append('# regression %s%d dx 0.02: R %.4e against %.4e +- %g %%: %s' % (
                r['wave'], r['angle'], r['R'], guard, 100 * GUARD_TOL, 'PASS' if passed else 'FAIL'))
    if any(abs(r['dx'] - 0.02) < 1e-9 for r in rows):
        lines.append('# overall: %s' % ('PASS' if ok else 'FAIL'))
    plot(rows, os.path.join('validation', 'oblique.png'))
    with open(os.path.join('validation', 'result_oblique.txt'), 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))
    return 0 if ok else 1


def plot(rows, png):
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(16, 4.8))
    angles = np.linspace(0, 80, 161)
    colours = {'P': 'C0', 'S': 'C3'}
    spacings = sorted({r['dx'] for r in rows}, reverse=True)
    marks = dict(zip(spacings, 'o^sD'))
    for wave in 'PS':
        ax[0].semilogy(angles, [max(lk.total(wave, a, SPEED['P'], SPEED['S']), 1e-7) for a in angles],
                       colours[wave], label='%s: Lysmer-Kuhlemeyer, plane wave' % wave)
        for dx in spacings:
            pts = [(r['angle'], r['R']) for r in rows if r['wave'] == wave and r['dx'] == dx]
            if pts:
                a, R = zip(*pts)
                ax[0].semilogy(a, R, marks[dx], color=colours[wave], mfc='none',
                               label='%s: SPH dx %g mm' % (wave, 1e3 * dx))
        for angle in sorted({r['angle'] for r in rows}):
            pts = [(r['dx'], r['R']) for r in rows if r['wave'] == wave and r['angle'] == angle]
            if pts:
                d, R = zip(*sorted(pts))
                style = {0: ':', 30: '--', 60: '-'}.get(angle, '-.')
                ax[1].loglog(1e3 * np.array(d), R, style + 'o', color=colours[wave],
                             label='%s %d°' % (wave, angle))
                lkb = [r['lk_beam'] for r in rows if r['wave'] == wave and r['angle'] == angle][0]
                if lkb > 1e-6:
                    ax[1].axhline(lkb, color=colours[wave], ls=style, lw=0.8, alpha=0.5)
    ax[0].set(xlabel='angle from the normal [°]', ylabel='reflected energy R', ylim=(1e-5, 1),
              title='(a) R against the angle')
    ax[0].legend(fontsize=7)
    ax[1].set(xlabel='dx [mm]', ylabel='R', title='(b) R against the spacing (thin: Lysmer-Kuhlemeyer, beam)')
    ax[1].legend(fontsize=7, ncol=2)
    shown = [r for r in rows if r['wave'] == 'P' and r['angle'] == 60]
    if shown:
        r = min(shown, key=lambda r: r['dx'])
        sc = ax[2].scatter(r['x'][:, 0], r['x'][:, 1], c=r['dv'], s=0.3, cmap='magma', rasterized=True)
        fig.colorbar(sc, ax=ax[2], label='|v(quiet) - v(reference)| [m/s]')
        ax[2].set(aspect='equal', xlabel='x [m]', ylabel='y [m]',
                  title='(c) P 60°, dx %g mm: what came back, at t_m' % (1e3 * r['dx']))
    fig.tight_layout()
    fig.savefig(png, dpi=110)


if __name__ == '__main__':
    sys.exit(main())
