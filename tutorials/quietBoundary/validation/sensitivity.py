#!/usr/bin/python3
"""quietBoundary: the answer's sensitivity to what the study does not give (its load width, amplitude
and domain size are not legible), at dx = 20 mm (./Allrun -sensitivity).
  - the strip's half-width b (0.05, 0.1, 0.2 m; the large domain): the peak u_y at MN1 and at the
    surface receivers, and the error against Lamb's problem for the same b (the amplitude scales
    everything linearly: elastic);
  - the quiet domain's size W = H (1.5, 2, 3 m): the error at MN1 and at the surface 1 m receiver
    against the large domain (MN2 sits 0.2 m from the boundaries of the 2 m domain only).
Writes validation/sensitivity.txt.   Usage: sensitivity.py RUNS_FOLDER
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))
import validate  # noqa: E402  (its readers and Lamb's solution)


def main():
    runs = sys.argv[1] if len(sys.argv) > 1 else 'runs'
    out = ['# b [m] | peak u_y [um]: MN1, surface 0.5 m, surface 1 m | RMS error / peak against Lamb: 0.5 m, 1 m  (large domain)']
    for b, run in ((0.05, 'sensitivity/large-b0.05'), (0.1, 'large-dx0.02'), (0.2, 'sensitivity/large-b0.2')):
        path = os.path.join(runs, run)
        t, u = validate.uy(path)
        p = validate.sgfcase.entry(os.path.join(path, 'system/halfSpace'), 'amplitude')
        pressure = [(s, p * f) for s, f in validate.history(path)]
        errs, xs = [], validate.probe_x(path)
        for k in (2, 3):
            uz, _ = validate.lamb2d.strip_surface_response(xs[k], b, t, pressure, validate.RHO, validate.K, validate.G)
            errs.append(validate.rms_error(t, u[:, k], t, -uz))
        out.append('%g | %.3f %.3f %.3f | %.4f %.4f' % (b, *(1e6 * np.abs(u[:, k]).max() for k in (0, 2, 3)), *errs))
    out.append('# W = H [m] | RMS error / peak against the large domain: MN1, surface 1 m')
    tl, big = validate.uy(os.path.join(runs, 'large-dx0.02'))
    for L, run in ((1.5, 'sensitivity/quiet-W1.5'), (2, 'quiet-dx0.02'), (3, 'sensitivity/quiet-W3')):
        t, u = validate.uy(os.path.join(runs, run))
        out.append('%g | %.4f %.4f' % (L, validate.rms_error(t, u[:, 0], tl, big[:, 0]),
                                       validate.rms_error(t, u[:, 3], tl, big[:, 3])))
    open('validation/sensitivity.txt', 'w').write('\n'.join(out) + '\n')
    print('\n'.join(out))
    return 0


if __name__ == '__main__':
    sys.exit(main())
