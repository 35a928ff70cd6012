#!/usr/bin/python3
"""modelSlope: the picture of the case as set up. It shows the particles of 0/ (soft clay, stiff clay,
the ghost walls), the gauges of system/gauges where the run will follow them, and the critical slip
surfaces of yieldAcceleration.py (its validation/yieldAcceleration.json, or computed here).

  geometry.py [CASE] [PNG]       (default: . and validation/geometry.png)
"""
import json
import os
import re
import subprocess
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from yieldAcceleration import ground, slope_parameters, yield_acceleration  # noqa: E402

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

GAUGES = {'accelerometers': ('No. 6', 'No. 7'), 'potentiometers': ('No. 11', 'No. 12', 'No. 16')}


def gauge_locations(case, name):
    text = subprocess.run([sgfcase.suite_app('sgfDictionary'), '-dict', os.path.join(case, 'system', 'controlDict'), '-entry',
                           'functions/%s/probeLocations' % name], capture_output=True, text=True,
                          check=True).stdout
    numbers = [float(w) for w in text.replace('(', ' ').replace(')', ' ').split()]
    return np.array(numbers).reshape(-1, 3)[:, :2]


def main():
    case = sys.argv[1] if len(sys.argv) > 1 else '.'
    png = sys.argv[2] if len(sys.argv) > 2 else os.path.join(case, 'validation', 'geometry.png')
    soil = sgfcase.read_cloud(case, '0')
    walls = sgfcase.read_cloud(case, '0', 'walls')
    recorded = open(os.path.join(case, '0', 'uniform', 'lagrangian', 'soil', 'cloudProperties')).read()
    stiff_index = re.search(r'materials\s*\(([^)]*)\)', recorded).group(1).split().index('stiff')
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(figsize=(12, 3.8))
    x, m = soil['positions'], soil['material'].astype(int)
    ax.scatter(x[m != stiff_index, 0], x[m != stiff_index, 1], s=1, c='#9ecae1', label='soft clay')
    ax.scatter(x[m == stiff_index, 0], x[m == stiff_index, 1], s=1, c='#636363', label='stiff clay')
    ax.scatter(walls['positions'][:, 0], walls['positions'][:, 1], s=1, c='#fdae6b', label='ghost walls (shaking)')
    for name, marker in (('accelerometers', '^'), ('potentiometers', 's')):
        for (gx, gy), label in zip(gauge_locations(case, name), GAUGES[name]):
            ax.plot(gx, gy, marker, color='red', ms=8, mfc='none' if marker == 's' else 'red')
            ax.annotate(label, (gx, gy), xytext=(4, 6), textcoords='offset points', color='red', fontsize=9)
    p = slope_parameters(case)
    saved = os.path.join(case, 'validation', 'yieldAcceleration.json')
    r = json.load(open(saved)) if os.path.exists(saved) else yield_acceleration(case)
    ci, po = r['circle'], r['polyline']
    t = np.linspace(np.pi, 2 * np.pi, 400)
    cx, cy = ci['xc'] + ci['R'] * np.cos(t), ci['yc'] + ci['R'] * np.sin(t)
    keep = cy <= ground(p, cx)
    ax.plot(cx[keep], cy[keep], 'k--', lw=1.2, label='critical circle: k_y %.2f g' % ci['ky'])
    x0, x1, y1, x2, y2, x3 = po['points']
    ax.plot([x0, x1, x2, x3], [ground(p, x0), y1, y2, ground(p, x3)], 'k:', lw=1.5,
            label='critical polyline: k_y %.2f g' % po['ky'])
    ax.set(aspect='equal', xlabel='x [m]', ylabel='y [m]', xlim=(-0.05, p['L'] + 0.05), ylim=(-0.05, 0.45),
           title='modelSlope: the geometry (face 1.6:1, back 2.1:1, Hs 31.3 cm on Hb 3.8 cm), '
                 'gauges and the limit-equilibrium surfaces (peak strengths)')
    ax.legend(loc='upper left', fontsize=8, markerscale=6, ncol=2)
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    print('wrote %s' % png)


if __name__ == '__main__':
    main()
