"""Read sphGeoFoam case output (OpenFOAM lagrangian clouds, ascii or binary) with numpy.

    import sys; sys.path.insert(0, os.path.join(os.environ['SGF_PROJECT_DIR'], 'etc', 'python'))
    import sgfcase
    times = sgfcase.times('.')                       # [(0.0, '0'), (0.05, '0.05'), ...]
    c = sgfcase.read_cloud('.', times[-1][1])        # dict: 'positions' (N,3), 'U' (N,3), 'epsilonP' (N,) ...
    d = sgfcase.read_dat('postProcessing/front/0/runout.dat')   # columns as a 2-D array
    t, v = sgfcase.read_probe('postProcessing/tip/0/displacement')  # v: (times, probes, components)
"""
import os
import re
import struct

import numpy as np

_NCOMP = {'labelField': 1, 'scalarField': 1, 'vectorField': 3, 'symmTensorField': 6}


def times(case):
    out = []
    for name in os.listdir(case):
        if name.startswith('.') or not os.path.isdir(os.path.join(case, name)):
            continue
        try:
            out.append((float(name), name))
        except ValueError:
            pass
    return sorted(out)


def _split_header(raw):
    m = re.search(rb'FoamFile\s*\{(.*?)\}', raw, re.S)
    header = {}
    if m:
        for k, v in re.findall(rb'(\w+)\s+([^;]*);', m.group(1)):
            header[k.decode()] = v.decode().strip().strip('"')
        body = raw[m.end():]
    else:
        body = raw
    body = re.sub(rb'^\s*(//[^\n]*\n\s*)*', b'', body)  # separator comment lines
    return header, body


def read_field(path):
    """Return (class, array) of one lagrangian field file (positions -> (N,3))."""
    with open(path, 'rb') as f:
        raw = f.read()
    header, body = _split_header(raw)
    cls = header.get('class', '')
    binary = header.get('format', 'ascii') == 'binary'
    m = re.match(rb'\s*(\d+)\s*\(', body)
    if not m:
        raise ValueError('%s: cannot find the list size' % path)
    n = int(m.group(1))
    pos = m.end()
    if cls.startswith('Cloud'):
        if binary:
            rec = struct.Struct('<c3dic')   # '(' 3 doubles int32 ')'
            out = np.empty((n, 3))
            p = pos
            while body[p:p + 1] in (b'\n', b' '):
                p += 1
            for i in range(n):
                _, x, y, z, _, _ = rec.unpack_from(body, p)
                out[i] = (x, y, z)
                p += rec.size
                while body[p:p + 1] in (b'\n', b' '):
                    p += 1
            return cls, out
        rows = re.findall(rb'\(\s*([-+0-9.eE]+)\s+([-+0-9.eE]+)\s+([-+0-9.eE]+)\s*\)', body[pos:])
        return cls, np.array(rows[:n], dtype=float).reshape(n, 3)
    k = _NCOMP.get(cls, 1)
    if binary:
        if cls == 'labelField':
            return cls, np.frombuffer(body, dtype='<i4', count=n, offset=pos).astype(np.int64)
        return cls, np.frombuffer(body, dtype='<f8', count=n * k, offset=pos).reshape((n, k) if k > 1 else n)
    text = body[pos:]
    text = text[:text.rfind(b')')]
    vals = np.array(text.replace(b'(', b' ').replace(b')', b' ').split(), dtype=float)
    return cls, vals.reshape((n, k) if k > 1 else n)


def read_cloud(case, time_name, cloud='soil'):
    d = os.path.join(case, time_name, 'lagrangian', cloud)
    out = {}
    for name in sorted(os.listdir(d)):
        cls, arr = read_field(os.path.join(d, name))
        out[name] = arr
    return out


def read_dat(path):
    rows = [l.split() for l in open(path) if l.strip() and not l.startswith('#')]
    return np.array(rows, dtype=float)


def wall_time(log='log.sphGeoFoam'):
    """The run's last ClockTime [s] from a solver log (nan when there is none)."""
    try:
        m = re.findall(r'ClockTime = ([0-9.]+)', open(log).read())
        return float(m[-1]) if m else float('nan')
    except OSError:
        return float('nan')


def read_probe(path):
    """An OpenFOAM probe file (probes, particleProbes, probeHistories): times and values
    shaped (times, probes, components)."""
    t, vals = [], []
    for line in open(path):
        if not line.strip() or line.startswith('#'):
            continue
        head, _, rest = line.strip().partition(' ')
        t.append(float(head))
        groups = re.findall(r'\(([^)]*)\)', rest)
        if groups:
            vals.append([[float(x) for x in g.split()] for g in groups])
        else:
            vals.append([[float(x)] for x in rest.split()])
    return np.array(t), np.array(vals)


def speed_error_plot(series, xlabel, ylabel, title, path='validation/speedError.png'):
    """Error against wall time, one line per series: (label, marker, walls, errors, dx_mm)."""
    import matplotlib
    matplotlib.use('Agg')
    import matplotlib.pyplot as plt
    fig, ax = plt.subplots(figsize=(5, 3.5))
    for label, marker, walls, errs, dxs in series:
        ax.plot(walls, errs, marker, label=label)
        for w, e, d in zip(walls, errs, dxs):
            ax.annotate('dx %g mm' % d, (w, e), fontsize=8)
    ax.set_xscale('log')
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.set_title(title)
    ax.legend(fontsize=8)
    fig.tight_layout()
    fig.savefig(path, dpi=130)
