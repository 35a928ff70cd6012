#!/usr/bin/python3
"""modelSlope -mesh: the slope drawn two ways, compared.
- The lattice: setParticles with regions (system/setParticlesDict), one spacing everywhere, with the
  slope's faces in steps of dx.
- The mesh: setParticles -mesh, one particle per cell of a blockMesh mesh (system/blockMeshDict). Its
  cells follow the faces exactly but vary in size.
Both give the soft and stiff clay's mass (per metre of width). They are compared with the exact areas
of the polygons of system/slope times rho, and the particles of both are drawn side by side.

  compareMesh.py LATTICE_CASE MESH_CASE   -> MESH_CASE/validation/compareMesh.png and result.txt
"""
import os
import re
import sys


sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
from yieldAcceleration import RHO, slope_parameters  # noqa: E402

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402


def clay_masses(case):
    soil = sgfcase.read_cloud(case, '0')
    recorded = open(os.path.join(case, '0', 'uniform', 'lagrangian', 'soil', 'cloudProperties')).read()
    names = re.search(r'materials\s*\(([^)]*)\)', recorded).group(1).split()
    m = soil['material'].astype(int)
    return {name: float(soil['mass'][m == k].sum()) for k, name in enumerate(names)}, soil, names


def main():
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    lattice, mesh = sys.argv[1:]
    p = slope_parameters(mesh)
    soft = p['Hs'] * ((p['xBackTop'] - p['xCrest']) + (p['xBackFoot'] - p['xToe'])) / 2
    stiff = p['L'] * p['Hb'] + p['Hs'] * ((p['L'] - p['xBackTop']) + (p['L'] - p['xBackFoot'])) / 2
    exact = {'soft': RHO * soft, 'stiff': RHO * stiff}
    lines = ['# modelSlope: the slope drawn by the lattice and by blockMesh (compareMesh.py)',
             '# clay  exact[kg/m]  lattice[kg/m] (error)  mesh[kg/m] (error)']
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(2, 1, figsize=(12, 6.5), sharex=True)
    drawn = []
    for case in (lattice, mesh):
        masses, soil, names = clay_masses(case)
        drawn.append((masses, len(soil['mass'])))
        a = ax[len(drawn) - 1]
        x, m = soil['positions'], soil['material'].astype(int)
        for k, name in enumerate(names):
            sel = m == k
            a.scatter(x[sel, 0], x[sel, 1], s=0.8, c='#9ecae1' if name == 'soft' else '#636363', label=name)
        a.set(aspect='equal', ylabel='y [m]')
    for clay in ('soft', 'stiff'):
        ml, mm = drawn[0][0].get(clay, 0.0), drawn[1][0].get(clay, 0.0)
        lines.append('%s %.3f %.3f (%+.2f %%) %.3f (%+.2f %%)' % (
            clay, exact[clay], ml, 100 * (ml / exact[clay] - 1), mm, 100 * (mm / exact[clay] - 1)))
    lines.append('particles: lattice %d, mesh %d' % (drawn[0][1], drawn[1][1]))
    ax[0].set_title('setParticles with regions: %d particles on one lattice' % drawn[0][1])
    ax[1].set_title('setParticles -mesh on a blockMesh mesh: %d particles, one per cell' % drawn[1][1])
    ax[1].set_xlabel('x [m]')
    os.makedirs(os.path.join(mesh, 'validation'), exist_ok=True)
    return sgfcase.finish(fig, ax, lines, True, os.path.join(mesh, 'validation', 'compareMesh.png'),
                          result=os.path.join(mesh, 'validation', 'result.txt'))


if __name__ == '__main__':
    sys.exit(main())
