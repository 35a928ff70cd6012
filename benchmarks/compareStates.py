#!/usr/bin/python3
"""Compare the final soil state of two runs of one case (benchmarks/compareBuilds).

    compareStates.py TIME_DIR_A TIME_DIR_B

Prints one line: `bit-identical` when every file under the two time folders is byte for byte the
same; otherwise the largest difference of the soil positions, relative to the extent of the
cloud, and of the velocities U, relative to the largest speed of A, with the number of files that
differ. Particles are matched by origId. Exit status 0 when bit-identical, 1 when not, 2 when the
states cannot be compared (another particle count, a missing file).
"""
import os
import sys

import numpy as np

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), '..', 'etc', 'python'))
import sgfcase  # noqa: E402


def files(top):
    out = set()
    for d, _, names in os.walk(top):
        out.update(os.path.relpath(os.path.join(d, n), top) for n in names)
    return out


def same_bytes(a, b):
    with open(a, 'rb') as fa, open(b, 'rb') as fb:
        return fa.read() == fb.read()


def soil(top):
    """positions, U and the origId order of the soil cloud in a time folder."""
    d = os.path.join(top, 'lagrangian', 'soil')
    x = sgfcase.read_field(os.path.join(d, 'positions'))[1]
    u = sgfcase.read_field(os.path.join(d, 'U'))[1] if os.path.exists(os.path.join(d, 'U')) else None
    ids = os.path.join(d, 'origId')
    order = np.argsort(sgfcase.read_field(ids)[1], kind='stable') if os.path.exists(ids) else np.arange(len(x))
    return x[order], None if u is None else u[order]


def main(a, b):
    fa, fb = files(a), files(b)
    if fa != fb:
        print('not comparable: files only in A: %s; only in B: %s'
              % (' '.join(sorted(fa - fb)) or '-', ' '.join(sorted(fb - fa)) or '-'))
        return 2
    differ = sorted(f for f in fa if not same_bytes(os.path.join(a, f), os.path.join(b, f)))
    if not differ:
        print('bit-identical')
        return 0
    try:
        xa, ua = soil(a)
        xb, ub = soil(b)
    except (OSError, ValueError) as e:
        print('differs (%d files), soil not readable: %s' % (len(differ), e))
        return 2
    if len(xa) != len(xb):
        print('differs: %d soil particles in A, %d in B' % (len(xa), len(xb)))
        return 2
    extent = max(np.ptp(xa, axis=0).max(), 1e-300)
    dx = np.abs(xa - xb).max()
    line = 'differs: positions %.2g of the extent (%.2g m)' % (dx / extent, dx)
    if ua is not None and ub is not None:
        umax = max(np.linalg.norm(ua, axis=1).max(), 1e-300)
        line += ', U %.2g of the largest speed' % (np.abs(ua - ub).max() / umax)
    print(line + '; %d of %d files differ (%s)' % (len(differ), len(fa), ' '.join(differ[:4]) + (' ...' if len(differ) > 4 else '')))
    return 1


if __name__ == '__main__':
    if len(sys.argv) != 3:
        sys.exit(__doc__)
    sys.exit(main(sys.argv[1], sys.argv[2]))
