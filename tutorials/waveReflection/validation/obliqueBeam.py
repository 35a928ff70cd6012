#!/usr/bin/python3
"""waveReflection -oblique: the box and the initial beam of one run (Allrun -oblique).

The beam is a plane wave of limited width. Its direction k = (sin a, -cos a) runs down at the angle a
from the bottom's normal, and e = (cos a, sin a) is across it. About its centre c0, with s = (x - c0).k and
q = (x - c0).e, its profile is
    f(s, q) = V0 r(s/sigma) T(q),   r(a) = (1 - 2 a^2) exp(-a^2) (a Ricker pulse: no mean),
    T(q) = 1 for |q| <= width/4, a cosine down to 0 at |q| = width/2.
- A P beam has v = f k and sigma = -(f/cp) (lambda I + 2 G k k^T).
- An S beam has v = f e and sigma = -(f/cs) G (e k^T + k e^T).
Each is the stress of a wave u(s - c t) going one way, along k (tension positive, plane strain).

  obliqueBeam.py geometry CASE   prints the entries x0 y0 W H endTime D for CASE/system/box. The beam
        starts 0.04 m above the bottom and clear of the other sides. The measurement time endTime is
        when its last part has gone through the bottom. By then every reflected wave (P and S, at their
        Snell angles) is inside the box. D is the depth a reference box needs below the bottom to hold
        all that went through by endTime, with nothing its own bottom sends back above y = 0 by then.
  obliqueBeam.py fields CASE     writes the beam's U and sigma into CASE/0/lagrangian/soil: the case's
        setFields, after setParticles.
"""
import os
import re
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

K, G, RHO = 7.3e9, 2.8e9, 2842.0
LAMBDA = K - 2 * G / 3
SPEED = {'P': np.sqrt((K + 4 * G / 3) / RHO), 'S': np.sqrt(G / RHO)}
RICKER_HALF = 3.5          # r(a) < 1e-4 of its peak beyond |a| = 3.5
BOTTOM_GAP, SIDE_GAP = 0.04, 0.15


def parameters(case):
    box = os.path.join(case, 'system', 'box')
    p = {k: sgfcase.entry(box, k) for k in ('dx', 'angle', 'sigma', 'width', 'V0', 'x0', 'y0')}
    p['wave'] = str(sgfcase.entry(box, 'wave'))
    if p['wave'] not in SPEED:
        sys.exit('%s: wave %s: expected P or S' % (box, p['wave']))
    return p


def directions(angle):
    a = np.radians(angle)
    return np.array([np.sin(a), -np.cos(a)]), np.array([np.cos(a), np.sin(a)])


def reflected_modes(wave, angle):
    """(speed, angle) of each reflected wave that carries energy away (Snell: sin/c is kept)."""
    p = np.sin(np.radians(angle)) / SPEED[wave]
    return [(c, np.arcsin(p * c)) for c in SPEED.values() if p * c < 1]


def geometry(p):
    k, e = directions(p['angle'])
    c = SPEED[p['wave']]
    cos_a = np.cos(np.radians(p['angle']))
    half_s, half_q = RICKER_HALF * p['sigma'], 0.5 * p['width']
    corners = np.array([s * k + q * e for s in (-half_s, half_s) for q in (-half_q, half_q)])
    y0 = BOTTOM_GAP - corners[:, 1].min()
    start = corners + np.array([0.0, y0])
    t_m = (start[:, 1].max() + 0.02) / (c * cos_a)          # the whole beam through y = 0
    points = list(start)
    arrival = start[:, 1] / (c * cos_a)                      # each corner reaches y = 0 ...
    foot = start[:, 0] + start[:, 1] * np.tan(np.radians(p['angle']))   # ... here
    rising = 0.0                                             # the fastest reflected wave's upward speed
    for speed, theta in reflected_modes(p['wave'], p['angle']):
        rising = max(rising, speed * np.cos(theta))
        d = speed * (t_m - arrival)
        points += list(np.column_stack([foot + d * np.sin(theta), d * np.cos(theta)]))
    points = np.array(points)
    x0 = SIDE_GAP - points[:, 0].min()
    up = lambda v: np.ceil(v / 0.1 - 1e-9) * 0.1
    W = up(points[:, 0].max() + x0 + SIDE_GAP)
    H = up(points[:, 1].max() + SIDE_GAP)
    D = up(max(c * cos_a, 0.5 * rising) * (t_m - arrival.min()) + SIDE_GAP)
    return {'x0': x0, 'y0': y0, 'W': W, 'H': H, 'endTime': t_m, 'D': D}


def profile(p, x):
    """The beam's f at the points x (N x 2), and its k and e."""
    k, e = directions(p['angle'])
    r = x - np.array([p['x0'], p['y0']])
    a, q = (r @ k) / p['sigma'], np.abs(r @ e)
    quarter = 0.25 * p['width']
    taper = np.where(q <= quarter, 1.0, 0.5 * (1 + np.cos(np.pi * np.clip((q - quarter) / quarter, 0, 1))))
    return p['V0'] * (1 - 2 * a ** 2) * np.exp(-a ** 2) * taper, k, e


def rewrite(path, rows):
    """Replaces the list of an ascii field file, its header kept."""
    text = open(path).read()
    m = re.search(r'\n(\d+)\n\(\n', text)
    if not m or 'format      ascii' not in text[:m.start()]:
        sys.exit('%s: expected an ascii field (writeFormat ascii in system/controlDict)' % path)
    with open(path + '.tmp', 'w') as f:
        f.write(text[:m.start() + 1] + '%d\n(\n%s\n)\n' % (len(rows), '\n'.join(rows)))
    os.replace(path + '.tmp', path)


def write_fields(case, p):
    x = sgfcase.read_cloud(case, '0')['positions'][:, :2]
    f, k, e = profile(p, x)
    d = k if p['wave'] == 'P' else e
    if p['wave'] == 'P':   # sigma = -(f/cp) (lambda I + 2 G k k)
        g = -f / SPEED['P']
        sxx, syy, sxy, szz = g * (LAMBDA + 2 * G * k[0] ** 2), g * (LAMBDA + 2 * G * k[1] ** 2), \
            g * 2 * G * k[0] * k[1], g * LAMBDA
    else:                  # sigma = -(f/cs) G (e k + k e)
        g = -f / SPEED['S'] * G
        sxx, syy, sxy, szz = g * 2 * e[0] * k[0], g * 2 * e[1] * k[1], g * (e[0] * k[1] + e[1] * k[0]), 0 * g
    folder = os.path.join(case, '0', 'lagrangian', 'soil')
    rewrite(os.path.join(folder, 'U'), ['(%.10g %.10g 0)' % (f_ * d[0], f_ * d[1]) for f_ in f])
    rewrite(os.path.join(folder, 'sigma'),
            ['(%.10g %.10g 0 %.10g 0 %.10g)' % t for t in zip(sxx, sxy, syy, szz)])


def main():
    if len(sys.argv) != 3 or sys.argv[1] not in ('geometry', 'fields'):
        sys.exit(__doc__)
    p = parameters(sys.argv[2])
    if sys.argv[1] == 'geometry':
        for key, value in geometry(p).items():
            print('%s %.6g' % (key, value))
    else:
        write_fields(sys.argv[2], p)


if __name__ == '__main__':
    main()
