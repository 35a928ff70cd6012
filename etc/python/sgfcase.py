"""Read sphGeoFoam case output (OpenFOAM lagrangian clouds, ascii or binary) with numpy.

A tutorial's validation script finds this module with the same two lines (SGF_PROJECT_DIR, which
etc/bashrc sets, or else the project that holds the script: tutorials/<name>/validation/):

    sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
        os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))
    import sgfcase
    times = sgfcase.times('.')                       # [(0.0, '0'), (0.05, '0.05'), ...]
    c = sgfcase.read_cloud('.', times[-1][1])        # dict: 'positions' (N,3), 'U' (N,3), 'epsilonP' (N,) ...
    d = sgfcase.read_dat_history('.', 'front', 'runout.dat')      # postProcessing/front/*/runout.dat: rows
    t, v = sgfcase.read_probe_history('.', 'tip', 'displacement')  # v: (times, probes, components)
    # (the *_history readers join the folders of a run restarted from its latest time; read_dat and
    # read_probe read one file)
    dx = sgfcase.entry('0/uniform/lagrangian/soil/cloudProperties', 'particleSpacing')  # 0.005
    plt = sgfcase.pyplot()                           # matplotlib.pyplot, headless (Agg)
    sgfcase.regression('runout', 0.3612)             # 'REGRESSION runout 0.3612' with SGF_REGRESSION_VALUES=1
    return sgfcase.finish(fig, ax.flat, lines, ok, 'validation/x.png')   # legends, PNG, result.txt, status
"""
import glob
import os
import re
import shutil
import struct
import sys
import time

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


def read_rows(path):
    """The rows of a whitespace table as lists of words, blank lines and lines starting with '#'
    left out (for tables with words in them, such as a tutorial's validation/results.txt)."""
    return [l.split() for l in open(path) if l.strip() and not l.startswith('#')]


def read_dat(path):
    """A table of numbers (a function object's .dat, a validation/*.txt) as a 2-D array, one row a
    line; blank lines and lines starting with '#' are left out."""
    return np.array(read_rows(path), dtype=float)


def suite_app(name):
    """The name of a suite application to run, once it is known to be on PATH; else the script stops
    with one line saying how to put it there (a validation run outside its tutorial's Allrun)."""
    if shutil.which(name) is None:
        sys.exit('%s: the suite application %s is not on PATH: source etc/bashrc of the suite first'
                 % (os.path.basename(sys.argv[0]), name))
    return name


def entry(path, key, default=None):
    """The value of the simple entry `key value;` of an OpenFOAM dictionary file: a float when it is
    a number, else its text. Comments (// and /* */) are skipped; the entry has to start its line
    (a top-level entry as written, not one inside a one-line sub-dictionary). An #eval, a $variable
    or a sub-dictionary is no simple entry (ValueError): read what the run recorded instead, e.g.
    particleSpacing [m] in <case>/0/uniform/lagrangian/soil/cloudProperties. Without the file or the
    entry: default, or KeyError when there is none."""
    try:
        text = open(path).read()
    except OSError:
        if default is not None:
            return default
        raise KeyError('%s: no such file (looking for %s)' % (path, key))
    text = re.sub(r'/\*.*?\*/|//[^\n]*', ' ', text, flags=re.S)   # comments, whichever opens first
    m = re.search(r'^\s*%s\s+([^;]*?)\s*;' % re.escape(key), text, re.M)
    if not m:
        if default is not None:
            return default
        raise KeyError('%s: no entry %s' % (path, key))
    value = m.group(1)
    if value.startswith('#') or '$' in value or '{' in value:
        raise ValueError('%s: %s %s is no simple entry (read what the run recorded)' % (path, key, value))
    try:
        return float(value)
    except ValueError:
        return value


def runout_front(x, dx, reach=None):
    """The run-out of a deposit: the furthest particle with at least two others within 1.5 dx, plus
    half a spacing (a few grains that run ahead on their own are not the deposit, as in the
    experiments). x: the coordinates the neighbours are counted in, (N,3), or x[:, :2] for a plane
    case; reach: each particle's distance along the run-out (default x[:, 0]; the radius for an
    axisymmetric collapse)."""
    from scipy.spatial import cKDTree
    crowd = np.array([len(n) - 1 for n in cKDTree(x).query_ball_point(x, 1.5 * dx)])
    reach = x[:, 0] if reach is None else reach
    return reach[crowd >= 2].max() + 0.5 * dx


def cpu_seconds(run):
    """The solver's last ExecutionTime [s] in RUN/log.sphGeoFoam: the tutorials' cost column (CPU
    seconds; on one thread the wall time). nan when there is no log or no such line."""
    log = os.path.join(run, 'log.sphGeoFoam')
    m = re.findall(r'ExecutionTime = ([0-9.]+) s', open(log).read()) if os.path.exists(log) else []
    return float(m[-1]) if m else float('nan')


def wall_time(log='log.sphGeoFoam'):
    """The run's wall time [s]: the last ClockTime of a solver log (nan when there is none), plus that of
    each earlier part LOG.part<N> left by a run restarted from its latest time. A part that was stopped
    before its summary (killed, or the machine went down) counts from the start in its header
    (`Date : Mon DD YYYY HH:MM:SS`) to its file's last change."""
    def last_clock(path):
        try:
            text = open(path).read()
        except OSError:
            return float('nan')
        m = re.findall(r'ClockTime = ([0-9.]+)', text)
        if m:
            return float(m[-1])
        start = re.search(r'^Date *: *(\w{3} +\d+ \d{4} \d\d:\d\d:\d\d)', text, re.M)
        if not start or path == log:
            return float('nan')
        t0 = time.mktime(time.strptime(' '.join(start.group(1).split()), '%b %d %Y %H:%M:%S'))
        return max(os.path.getmtime(path) - t0, 0.0)
    return last_clock(log) + sum(last_clock(p) for p in glob.glob(glob.escape(log) + '.part[0-9]*'))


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


def regression(name, value):
    """With SGF_REGRESSION_VALUES=1 in the environment: prints the line `REGRESSION name value`, the
    value at full precision (benchmarks/compareRegressions compares two builds by these lines);
    otherwise nothing. name: no spaces, unique within one validation run."""
    if os.environ.get('SGF_REGRESSION_VALUES') == '1':
        print('REGRESSION %s %.17g' % (name, value), flush=True)


def guard(label, value, want, rel, tol=None):
    """A regression guard of a coarse run: value against the recorded want within rel (relative),
    or within tol (absolute) where tol is given. A want of None (not recorded) fails.
    Returns (passed, line); the line says what was checked. The tolerances are the tutorials' own,
    each shown in its README to fail when a physical parameter changes slightly."""
    if want is None:
        return False, 'regression %s: %.5g, no recorded value: FAIL' % (label, value)
    if tol is None:
        tol = rel * abs(want)
    passed = abs(value - want) <= tol
    share = '' if rel is None else ' (%g %%)' % (100 * rel)
    return passed, 'regression %s: %.5g against %.5g +- %.2g%s: %s' % (
        label, value, want, tol, share, 'PASS' if passed else 'FAIL')


PLOT_DEFAULTS = {'savefig.dpi': 130}   # the project's plots: the dpi of a figure saved without one


def pyplot():
    """matplotlib.pyplot for a headless run (the Agg backend: no display needed) with the
    project's PLOT_DEFAULTS."""
    import matplotlib
    matplotlib.use('Agg')
    matplotlib.rcParams.update(PLOT_DEFAULTS)
    import matplotlib.pyplot as plt
    return plt


def runs_by_spacing(runs, prefix):
    """The run folders runs/<prefix>dx<spacing>, coarsest first: [(dx, path), ...]."""
    import glob
    found = [(float(p.rsplit('dx', 1)[1]), p) for p in glob.glob(os.path.join(runs, prefix + 'dx*'))]
    return sorted(found, reverse=True)


ENERGY_COLUMNS = ('Time K E_el W_walls W_loads W_gravity W_quietIn D_quiet D_viscous W_stress D_plastic input '
                  'error relError').split()   # functionObjects/energyBalance's energyBalance.dat


def output_parts(run, name, filename):
    """A function object's files over a run's restarts, postProcessing/NAME/<start time>/FILENAME, as
    (start time, path) in time order (a restart from its latest time starts a new folder)."""
    folder = os.path.join(run, 'postProcessing', name)
    if not os.path.isdir(folder):
        return []
    return [(t, os.path.join(folder, n, filename)) for t, n in times(folder)
            if os.path.isfile(os.path.join(folder, n, filename))]


def _trimmed(parts):
    """(start, t, values) of each part in time order -> the same parts, each up to the start of the next
    (the rows an interrupted part wrote beyond the restart time are recomputed by the next part)."""
    out = []
    for k, (start, t, v) in enumerate(parts):
        if k + 1 < len(parts):
            end = parts[k + 1][0]
            keep = t < end - 1e-12 * max(1.0, abs(end))
            t, v = t[keep], v[keep]
        out.append((start, t, v))
    return out


def _stitched(parts):
    """The trimmed parts joined: t, values of the whole run."""
    parts = _trimmed(parts)
    return np.concatenate([p[1] for p in parts]), np.concatenate([p[2] for p in parts])


def read_probe_history(run, name, filename):
    """read_probe over every part of a restarted run (output_parts), stitched in time."""
    parts = [(start,) + read_probe(path) for start, path in output_parts(run, name, filename)]
    if not parts:
        raise OSError('no %s/*/%s in %s/postProcessing' % (name, filename, run))
    return _stitched(parts)


def _dat_parts(run, name, filename):
    """(start, t, rows) of each part of a run's table (read_dat: time first) that has rows."""
    parts = []
    for start, path in output_parts(run, name, filename):
        d = read_dat(path)
        if d.size:
            d = d.reshape(-1, d.shape[-1])
            parts.append((start, d[:, 0], d))
    if not parts:
        raise OSError('no rows in %s/*/%s in %s/postProcessing' % (name, filename, run))
    return parts


def read_dat_history(run, name, filename):
    """read_dat (rows of numbers, time first) over every part of a restarted run, stitched in time."""
    return _stitched(_dat_parts(run, name, filename))[1]


ENERGY_STATES = ('K', 'E_el')   # the other columns but Time and relError are sums since the part started


def energy_balance(run, name='balance'):
    """The energyBalance table of a run as a dict of columns (ENERGY_COLUMNS), and the balance error at
    the last written row relative to the largest input work of the run (relError: the function object
    tracks that largest input at every step, not only at the written rows). A restarted run's parts
    each count their works from their own start, so each later part's sums are raised by the earlier
    parts' sums at its start, and relError is taken over the written rows."""
    raw = _dat_parts(run, name, 'energyBalance.dat')
    if len(raw) == 1:
        cols = {k: raw[0][2][:, i] for i, k in enumerate(ENERGY_COLUMNS)}
        return cols, float(cols['relError'][-1])
    sums = [i for i, k in enumerate(ENERGY_COLUMNS) if k not in ENERGY_STATES + ('Time', 'relError')]
    offset, pieces = np.zeros(len(ENERGY_COLUMNS)), []
    for k, (start, _, d) in enumerate(_trimmed(raw)):
        if k > 0:   # the earlier part's sums at this part's start, read from its untrimmed rows
            prev = raw[k - 1][2]
            offset[sums] += [np.interp(start, prev[:, 0], prev[:, i]) for i in sums]
        pieces.append(d + offset)
    whole = np.vstack(pieces)
    cols = {k: whole[:, i] for i, k in enumerate(ENERGY_COLUMNS)}
    largest = np.maximum.accumulate(np.abs(cols['input']))
    cols['relError'] = np.where(largest > 0, cols['error'] / np.where(largest > 0, largest, 1.0), 0.0)
    return cols, float(cols['relError'][-1])


def energy_balance_lines(paths, goal=0.01):
    """One line per run with an energyBalance table (input, quiet, viscous, the error at the end), and a
    last line with the largest error against the goal (reported: not a guard)."""
    lines, worst = [], 0.0
    for path in paths:
        if not output_parts(path, 'balance', 'energyBalance.dat'):
            continue
        c, err = energy_balance(path)
        worst = max(worst, abs(err))
        lines.append('energy balance %s: input %.4g J/m, quiet %.4g, viscous %.4g, error %.3g %% of the input'
                     % (os.path.basename(path), c['input'][-1], c['D_quiet'][-1], c['D_viscous'][-1], 100 * err))
    lines.append('energy balance: largest error %.3g %% of the input work (goal <= %g %%: %s)'
                 % (100 * worst, 100 * goal, 'met' if worst <= goal else 'not met'))
    return lines


def finish(fig, axes, lines, ok, png, result='validation/result.txt', grid='major'):
    """The end of a validation: grid and legend on every axis, the figure saved to png, the line
    'overall: PASS|FAIL' appended, the lines written to result and printed; returns the exit status."""
    for a in axes:
        a.grid(alpha=0.3, which=grid)
        a.legend(fontsize=7)
    fig.tight_layout()
    fig.savefig(png)
    lines.append('overall: %s' % ('PASS' if ok else 'FAIL'))
    with open(result, 'w') as f:
        f.write('\n'.join(lines) + '\n')
    print('\n'.join(lines))
    return 0 if ok else 1


def speed_error_plot(series, xlabel, ylabel, title, path='validation/speedError.png'):
    """Error against wall time, one line per series: (label, marker, walls, errors, dx_mm)."""
    plt = pyplot()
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
