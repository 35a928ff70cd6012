#!/usr/bin/python3
"""modelSlope: the slope's yield acceleration k_y by limit equilibrium, for the Newmark rigid block.

Undrained (phi = 0), pseudo-static: a horizontal acceleration k g towards the face (x small), the
least k for which some sliding mass has a factor of safety 1. Two families of slip surfaces, per metre
of width (Duncan, Wright & Brandon 2014, Soil Strength and Slope Stability, 2nd ed., Ch. 6-7):
- Circles (the Swedish circle; for phi = 0 the ordinary and Bishop's methods agree, since the normal
  force on the arc does no work). A circle of centre (xc, yc) and radius R cuts out a mass that turns
  clockwise, the face going down and away:
      M_g = sum m g (x - xc),  M_s = sum m g (yc - y),  M_c = R sum_arc c ds,
      k_y = (M_c - M_g) / M_s,  FS(0) = M_c / M_g.
- Polylines of three segments from the face or the ground in front of it to the crest or the back.
  These are Janbu's simplified method: force equilibrium, no interslice shear, with his correction
  f0 = 1 + 0.69 (d/l - 1.4 (d/l)^2) for c-only soil (d the mass's depth, l its length). For
  slices of width b and base angle a (rising towards the back), and for phi = 0:
      f0 sum c b / cos^2 a = sum W tan a + k sum W,
  which gives k_y. The polylines can follow the soft clay's boundary with the stiff back, where the
  soft clay leans on it. Each base takes the cohesion of the clay just above it, inside the mass.
The soil is the case's geometry (system/slope, read through sgfDictionary so that its #eval entries
are evaluated), rasterised at 2 mm; arcs are sampled every 0.25 degrees, polylines in 400 slices.
Surfaces may not cut the box: they stay above its base and inside its ends. Circle centres are
searched on a grid and then refined; polylines by Nelder-Mead from 40 starts.

  yieldAcceleration.py [CASE] [-strength peak|residual|FACTOR|case]
    peak (the default) and residual: the clays' measured strengths (Wartman 1999; the soft clay's peak is
    the one Wartman et al. 2001 used for their Newmark block); FACTOR: FACTOR x peak; case: the peaks
    the case itself has (CASE/constant/cloudProperties, materials/<soft|stiff>/softening/cPeak)
Prints k_y, FS(0) and the critical surfaces; writes validation/yieldAcceleration.txt and .json.
"""
import json
import os
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

RHO, GRAVITY = 1390.0, 9.81
STRENGTH = {'peak': {'soft': 2.68e3, 'stiff': 5.90e3}, 'residual': {'soft': 1.77e3, 'stiff': 4.03e3}}
KEYS = ('Hb', 'Hs', 'face', 'back', 'L', 'xToe', 'xCrest', 'xBackTop', 'xBackFoot', 'yTop')


def dictionary_entry(path, key):
    """One number of a dictionary, its #include and #eval entries resolved by sgfDictionary."""
    text = subprocess.run([sgfcase.suite_app('sgfDictionary'), '-dict', path, '-entry', key],
                          capture_output=True, text=True, check=True).stdout
    return float(text.split()[0])


def case_strengths(case):
    """The soft and stiff clays' peak cohesions [Pa] of CASE (its constant/cloudProperties)."""
    path = os.path.join(case, 'constant', 'cloudProperties')
    out = {}
    for k in ('soft', 'stiff'):
        key = 'materials/%s/softening/cPeak' % k
        try:
            out[k] = dictionary_entry(path, key)
        except (subprocess.CalledProcessError, ValueError, IndexError) as e:
            detail = (getattr(e, 'stderr', '') or '').strip()
            sys.exit("yieldAcceleration.py -strength case: %s has no number at '%s' (the peak cohesion [Pa] of "
                     "the clays 'soft' and 'stiff')%s" % (path, key, ': ' + detail if detail else ''))
    return out


def slope_parameters(case):
    """The slope's dimensions from CASE/system/slope, evaluated by sgfDictionary."""
    path = os.path.join(case, 'system', 'slope')
    return {key: dictionary_entry(path, key) for key in KEYS}


class Soil:
    """The soil on a raster of spacing h: which cells are soil, and the cohesion of each."""

    def __init__(self, p, c_soft, c_stiff, h=0.002):
        self.p, self.h = p, h
        self.x = np.arange(0.5 * h, p['L'], h)
        self.y = np.arange(0.5 * h, p['yTop'], h)
        X, Y = np.meshgrid(self.x, self.y, indexing='ij')
        soil = (Y < p['Hb']) | (X >= p['xToe'] + p['face'] * (Y - p['Hb']))
        stiff = (Y < p['Hb']) | (X >= p['xBackFoot'] + p['back'] * (Y - p['Hb']))
        self.c = np.where(soil, np.where(stiff, c_stiff, c_soft), 0.0)
        self.cells = np.column_stack([X[soil], Y[soil]])
        self.weight = RHO * GRAVITY * h * h

    def cohesion(self, px, py):
        """c at points (0 outside the soil and outside the raster)."""
        i = np.floor(px / self.h).astype(int)
        j = np.floor(py / self.h).astype(int)
        inside = (i >= 0) & (i < len(self.x)) & (j >= 0) & (j < len(self.y))
        out = np.zeros(px.shape)
        out[inside] = self.c[i[inside], j[inside]]
        return out


def best_for_centre(soil, xc, yc, radii, theta):
    """(k_y, FS0, R) of the critical circle about (xc, yc) among the radii."""
    d = np.hypot(soil.cells[:, 0] - xc, soil.cells[:, 1] - yc)
    order = np.argsort(d)
    d = d[order]
    cum_g = np.concatenate([[0], np.cumsum(soil.weight * (soil.cells[order, 0] - xc))])
    cum_s = np.concatenate([[0], np.cumsum(soil.weight * (yc - soil.cells[order, 1]))])
    n_in = np.searchsorted(d, radii)
    Mg, Ms = cum_g[n_in], cum_s[n_in]
    px = xc + radii[:, None] * np.cos(theta)[None, :]
    py = yc + radii[:, None] * np.sin(theta)[None, :]
    c = soil.cohesion(px, py)
    Mc = radii * np.sum(c, axis=1) * radii * (theta[1] - theta[0])
    # no circle through the box: below its base, or through an end wall where the soil is
    cuts_end = np.any(((px < 0) & (py > 0) & (py < soil.p['Hb'])) |
                      ((px > soil.p['L']) & (py > 0) & (py < soil.p['yTop'])), axis=1)
    ok = (radii <= yc) & ~cuts_end & (Ms > 0) & (Mg > 0) & (n_in > 50)
    if not ok.any():
        return np.inf, np.inf, np.nan
    ky = np.where(ok, (Mc - Mg) / np.where(Ms > 0, Ms, 1), np.inf)
    fs = np.where(ok, Mc / np.where(Mg > 0, Mg, 1), np.inf)
    k = int(np.argmin(ky))
    return ky[k], fs.min(), radii[k]


def critical_circle(soil, xs, ys, dr):
    theta = np.radians(np.arange(180.0, 360.0, 0.25))   # the lower half: the arc below the centre
    best = (np.inf, np.inf, np.nan, np.nan, np.nan)
    fs_min = np.inf
    for xc in xs:
        for yc in ys:
            radii = np.arange(max(yc - soil.p['yTop'], 0) + dr, yc + 1e-12, dr)
            if len(radii) == 0:
                continue
            ky, fs, R = best_for_centre(soil, xc, yc, radii, theta)
            fs_min = min(fs_min, fs)
            if ky < best[0]:
                best = (ky, fs, xc, yc, R)
    return best[0], fs_min, best[2:]


def ground(p, x):
    """The soil's top: the base layer in front of the toe, the face, the crest and the back."""
    return np.clip(p['Hb'] + (x - p['xToe']) / p['face'], p['Hb'], p['yTop'])


def polyline_ky(p, c, v):
    """(k_y, FS(0)) of the polyline (x0, g(x0)) (x1 y1) (x2 y2) (x3, g(x3)) by Janbu's simplified method
    (inf where the surface is not admissible)."""
    x0, x1, y1, x2, y2, x3 = v
    if not (0 <= x0 < x1 < x2 < x3 <= p['L']) or min(y1, y2) < 0:
        return np.inf, np.inf
    px, py = np.array([x0, x1, x2, x3]), np.array([ground(p, x0), y1, y2, ground(p, x3)])
    edges = np.linspace(x0, x3, 401)
    xm, b = 0.5 * (edges[1:] + edges[:-1]), np.diff(edges)
    yb = np.interp(xm, px, py)
    h = ground(p, xm) - yb
    if np.any(h[5:-5] <= 0):
        return np.inf, np.inf
    slope = np.diff(py) / np.diff(px)
    tan_a = slope[np.clip(np.searchsorted(px, xm) - 1, 0, 2)]
    W = RHO * GRAVITY * np.maximum(h, 0) * b
    stiff = (yb + 1e-4 < p['Hb']) | (xm >= p['xBackFoot'] + p['back'] * (yb + 1e-4 - p['Hb']))
    cb = np.where(stiff, c['stiff'], c['soft']) * b * (1 + tan_a ** 2)          # c b / cos^2 a
    ratio = h.max() / (x3 - x0)
    f0 = 1 + 0.69 * (ratio - 1.4 * ratio ** 2)
    drive = np.sum(W * tan_a)
    return (f0 * cb.sum() - drive) / W.sum(), (f0 * cb.sum() / drive if drive > 0 else np.inf)


def critical_polyline(p, c, starts=40, seed=1):
    from scipy.optimize import minimize
    rng = np.random.default_rng(seed)
    guesses = [[p['xToe'], p['xBackFoot'], p['Hb'] + 0.003, 0.5 * (p['xBackFoot'] + p['xBackTop']),
                0.5 * (p['Hb'] + p['yTop']), p['xBackTop'] + 0.02]]                 # along the back interface
    for _ in range(starts - 1):
        x = np.sort(rng.uniform([0.05, 0.3, 0.5, 0.8], [0.6, 0.9, 1.2, p['L'] - 0.01]))
        guesses.append([x[0], x[1], rng.uniform(0.01, 0.3), x[2], rng.uniform(0.05, 0.33), x[3]])
    best = (np.inf, np.inf, None)
    for g in guesses:
        r = minimize(lambda v: min(polyline_ky(p, c, v)[0], 1e3), g, method='Nelder-Mead',   # 1e3: not admissible
                     options={'xatol': 1e-4, 'fatol': 1e-5, 'maxiter': 3000})
        ky, fs = polyline_ky(p, c, r.x)
        if ky < best[0]:
            best = (ky, fs, r.x)
    return best


def yield_acceleration(case='.', strength='peak'):
    p = slope_parameters(case)
    if strength in STRENGTH:
        c = STRENGTH[strength]
    elif strength == 'case':
        c = case_strengths(case)
    else:
        try:
            factor = float(strength)
        except ValueError:
            sys.exit("yieldAcceleration.py: -strength expects peak, residual, case or a factor, found '%s'" % strength)
        c = {k: factor * v for k, v in STRENGTH['peak'].items()}
    soil = Soil(p, c['soft'], c['stiff'])
    ky, fs, (xc, yc, R) = critical_circle(soil, np.arange(0.2, 1.3, 0.05), np.arange(0.40, 1.6, 0.05), 0.005)
    ky, fs2, (xc, yc, R) = critical_circle(soil, np.arange(xc - 0.05, xc + 0.051, 0.01),
                                           np.arange(yc - 0.05, yc + 0.051, 0.01), 0.002)
    ky_poly, fs_poly, v = critical_polyline(p, c)
    return {'circle': {'ky': ky, 'FS0': min(fs, fs2), 'xc': xc, 'yc': yc, 'R': R},
            'polyline': {'ky': ky_poly, 'FS0': fs_poly, 'points': v},
            'ky': min(ky, ky_poly), 'c_soft': c['soft'], 'c_stiff': c['stiff']}


def main():
    args = sys.argv[1:]
    strength = 'peak'
    if '-strength' in args:
        i = args.index('-strength')
        strength = args[i + 1]
        del args[i:i + 2]
    case = args[0] if args else '.'
    r = yield_acceleration(case, strength)
    ci, po = r['circle'], r['polyline']
    x0, x1, y1, x2, y2, x3 = po['points']
    line = ('k_y %.4f g (c soft %.0f Pa, stiff %.0f Pa)\n'
            'circle    k_y %.4f g  FS(0) %.3f  centre (%.3f %.3f) m  radius %.3f m\n'
            'polyline  k_y %.4f g  FS(0) %.3f  (%.3f %.3f) (%.3f %.3f) (%.3f %.3f) (%.3f %.3f) m'
            % (r['ky'], r['c_soft'], r['c_stiff'], ci['ky'], ci['FS0'], ci['xc'], ci['yc'], ci['R'],
               po['ky'], po['FS0'], x0, ground(slope_parameters(case), x0), x1, y1, x2, y2, x3,
               ground(slope_parameters(case), x3)))
    print(line)
    os.makedirs(os.path.join(case, 'validation'), exist_ok=True)
    with open(os.path.join(case, 'validation', 'yieldAcceleration.txt'), 'w') as f:
        f.write('# limit equilibrium, phi = 0, pseudo-static (yieldAcceleration.py), strength %s\n%s\n'
                % (strength, line))
    po['points'] = [float(v) for v in po['points']]
    with open(os.path.join(case, 'validation', 'yieldAcceleration.json'), 'w') as f:
        json.dump(r, f, indent=1, default=float)


if __name__ == '__main__':
    main()
