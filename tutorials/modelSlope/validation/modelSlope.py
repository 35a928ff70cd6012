#!/usr/bin/python3
"""modelSlope validation: what an engineer reads from the shaking-table slope, against what the study
states (Chen 2013, Sections 3.5.4 and 3.6; README).

Stage (b), the record (runs/viscoplastic-*, runs/rateIndependent-*):
- Potentiometers 11 (face), 12 and 16 (crest). Their horizontal displacement relative to the table
  (particleProbes relativeTo base) is counted from the settled slope at t = SETTLED, before the shaking
  (the record is quiet for its first 3.5 s). It is low-passed at 1 Hz, zero phase (Butterworth order 4),
  as the study plots it; negative is away from the slope. The study gives no magnitudes. It says the
  displacements start to grow after about 10 s, and that all three went out of range at 25-30 s.
- Accelerometers 6 and 7: 5 %-damped response spectra (responseSpectrum -probe) from t = SETTLED on, and
  the table's (responseSpectrum on the processed record). The study: No. 6 peaks between 5 and 10 Hz,
  No. 7 at about 5 Hz.
- Newmark's rigid block (newmark) for the same processed motion, with the yield acceleration of
  yieldAcceleration.py (limit equilibrium, peak strengths), beside potentiometer 11's displacement.
- The energy balance at the end (energyBalance).
Stage (a), the sweep (runs/sweep-*): the spectrum at accelerometer 7 and its peaks, and the transfer
function |A7(f)/A_table(f)| (Fourier amplitudes, smoothed over 0.5 Hz), with its peaks. The study:
a peak at about 8.3 Hz (0.12 s), and two peaks, of the soft-clay slope and of the stiff-clay base.

Writes RUN/validation/result.txt and RUN/validation/modelSlope.png.   Usage: modelSlope.py RUN
"""
import os
import subprocess
import sys

import numpy as np
from scipy.signal import butter, find_peaks, sosfiltfilt

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402

SETTLED = 3.0          # s: the slope at rest under its weight, before the record's shaking starts
# Regression guard: the coarse run of tests/regression/modelSlopeCoarse.sh (./Allrun -dx 0.02 -endTime 12):
# potentiometer 11's displacement at the end [m] and accelerometer 7's highest spectral peak [s]. The runs
# are deterministic, so the tolerances are tight; a 5 % change of the soft clay's peak strength moves the
# displacement from -0.36 to -0.22 cm (README), well past them.
GUARD = {('viscoplastic', 0.02, 12.0): {'u11': -0.0036232, 'T7': 0.09},
         ('quietSides', 0.02, 12.0): {'u11': -0.0077217, 'T7': 0.09}}
SIDE_DRIFT = 1e-4      # m: the quiet side walls' static free field holds the soil beside them to this at SETTLED
GUARD_TOL_U, GUARD_TOL_T = 0.02, 0.0051
POTENTIOMETERS = ('No. 11 (face)', 'No. 12 (crest)', 'No. 16 (crest, back)')
ACCELEROMETERS = ('No. 6', 'No. 7')


def entry(run, key):
    """An entry of the table's motion in RUN/constant/cloudProperties (the base wall's), evaluated by
    sgfDictionary; None where there is none."""
    out = subprocess.run([sgfcase.suite_app('sgfDictionary'), '-case', run, '-dict', os.path.join(run, 'constant', 'cloudProperties'),
                          '-entry', 'boundaries/base/motion/' + key], capture_output=True, text=True)
    return out.stdout.strip().strip('"') if out.returncode == 0 else None


def uniform(t, values, dt):
    """values (len(t), ...) resampled linearly at the step dt from t[0]."""
    tu = np.arange(t[0], t[-1], dt)
    flat = values.reshape(len(t), -1)
    return tu, np.column_stack([np.interp(tu, t, flat[:, k]) for k in range(flat.shape[1])])


def utility(run, args):
    out = subprocess.run(args, cwd=run, capture_output=True, text=True)
    if out.returncode != 0:
        raise SystemExit('%s in %s failed:\n%s%s' % (' '.join(args), run, out.stdout, out.stderr))
    return out.stdout


def motion_options(run):
    """The table's record and processing as the utilities' arguments, its scale and time scale."""
    f = float(entry(run, 'timeScale') or 1)
    # a record compressed in time is the same samples at the step f dt; its filters' corners, in record
    # time, are corners / f in model time (the same digital filters)
    args = ['-record', entry(run, 'file'), '-dt', '%.10g' % (f * float(entry(run, 'deltaT'))),
            '-units', entry(run, 'units')]
    for key, flag, factor in (('baseline', '-baseline', None), ('highpass', '-highpass', 1 / f),
                              ('lowpass', '-lowpass', 1 / f), ('causal', '-causal', None)):
        value = entry(run, 'processing/' + key)
        if value is not None:
            args += [flag, value if factor is None else '%.10g' % (factor * float(value))]
    return args, float(entry(run, 'scale') or 1), f


def spectrum(run, name):
    d = sgfcase.read_dat(os.path.join(run, 'postProcessing', 'responseSpectrum', name + '.dat'))
    return d[:, 0], d[:, 3]          # period [s], PSA [g]


def peaks_hz(T, psa, n=2):
    """The n highest peaks of a spectrum, as frequencies, highest first."""
    i, _ = find_peaks(psa)
    i = i[np.argsort(psa[i])[::-1]][:n]
    return [(1 / T[k], psa[k]) for k in i]


def probe_spectra(run):
    """Response spectra of accelerometers 6 and 7 (x) after SETTLED, by responseSpectrum."""
    t, a = sgfcase.read_probe_history(run, 'accelerometers', 'acceleration')
    keep = t >= SETTLED
    path = os.path.abspath(os.path.join(run, 'postProcessing', 'accelerometers', 'shaking.dat'))
    with open(path, 'w') as f:         # the probe file from SETTLED on, as responseSpectrum reads it
        f.write('# accelerometers from t = %g s (modelSlope.py)\n' % SETTLED)
        for ti, ai in zip(t[keep], a[keep]):
            f.write('%.10g %s\n' % (ti, ' '.join('(%.10g %.10g %.10g)' % tuple(v) for v in ai)))
    out = {}
    for k, name in enumerate(('acc6', 'acc7')):
        utility(run, ['responseSpectrum', '-probe', path, '-column', str(1 + 3 * k), '-dt', '0.002',
                      '-periods', '0.01:0.005:2', '-name', name, '-noPlot'])
        out[name] = spectrum(run, name)
    return out, t, a


def potentiometers(run, end=None):
    """t, the potentiometers' x displacement from SETTLED and its 1 Hz low-pass (zero phase); the
    history cut at `end` [s] before filtering, when given (compareRuns.py: runs of other lengths)."""
    t, u = sgfcase.read_probe_history(run, 'potentiometers', 'displacement')
    tu, ux = uniform(t, u[:, :, 0], 0.01)
    if end is not None:
        keep = tu <= end + 1e-9
        tu, ux = tu[keep], ux[keep]
    ux -= ux[np.searchsorted(tu, SETTLED)]
    low = sosfiltfilt(butter(4, 1.0, 'lowpass', fs=100, output='sos'), ux, axis=0)
    return tu, ux, low


def onset(t, u, level):
    """The first time from SETTLED on when |u| reaches level (before it, u is the settling)."""
    i = np.nonzero((t >= SETTLED) & (np.abs(u) >= level))[0]
    return t[i[0]] if len(i) else float('nan')


def main():
    if len(sys.argv) != 2:
        sys.exit(__doc__)
    run = sys.argv[1]
    os.makedirs(os.path.join(run, 'validation'), exist_ok=True)
    sweep = entry(run, 'type') == 'sineSweep'
    lines = ['# modelSlope %s (modelSlope.py)' % os.path.basename(run.rstrip('/'))]
    spectra, t_acc, a_acc = probe_spectra(run)
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(1, 3, figsize=(17, 4.6))
    for name, label in zip(('acc6', 'acc7'), ACCELEROMETERS):
        T, psa = spectra[name]
        ax[1].semilogx(T, psa, label='SPH accelerometer %s' % label)
        lines.append('spectrum accelerometer %s: peaks %s' % (
            label, ', '.join('%.2f Hz (%.3f s, %.3f g)' % (f, 1 / f, s) for f, s in peaks_hz(T, psa))))
    if sweep:
        lines += transfer_function(run, t_acc, a_acc, ax[0])
    else:
        args, scale, _ = motion_options(run)
        utility(run, ['responseSpectrum'] + args + ['-name', 'table', '-noPlot', '-periods', '0.01:0.005:2'])
        T, psa = spectrum(run, 'table')
        ax[1].semilogx(T, scale * psa, 'k', lw=0.8, label='the table (record x %g)' % scale)
        tu, ux, low = potentiometers(run)
        for k, label in enumerate(POTENTIOMETERS):
            ax[0].plot(tu, 100 * low[:, k], label='SPH potentiometer %s' % label)
            lines.append('potentiometer %s: %.2f cm at %.1f s (1 Hz low-pass; from %g s); |u| 1 mm at %.1f s, '
                         '1 cm at %.1f s' % (label, 100 * low[-1, k], tu[-1], SETTLED,
                                             onset(tu, low[:, k], 1e-3), onset(tu, low[:, k], 1e-2)))
        lines += newmark(run, args, scale, ax[0])
        ax[0].set(xlabel='t [s]', ylabel='horizontal displacement [cm]',
                  title='(a) potentiometers, relative to the table, 1 Hz low-pass')
    ax[1].set(xlabel='period [s]', ylabel='PSA [g], 5 % damping', title='(b) response spectra')
    c, err = sgfcase.energy_balance(run)
    lines.append('energy balance at %.1f s: input %.4g J/m, plastic %.4g, viscous %.4g, error %.3g %% of the input'
                 % (c['Time'][-1], c['input'][-1], c['D_plastic'][-1], c['D_viscous'][-1], 100 * err))
    ax[2].plot(c['Time'], c['input'], 'k', label='input work (walls + gravity)')
    for key, label in (('K', 'kinetic'), ('D_plastic', 'plastic'), ('D_viscous', 'viscous (AV)')):
        ax[2].plot(c['Time'], c[key], label=label)
    ax[2].plot(c['Time'], c['error'], 'r:', label='balance error')
    ax[2].set(xlabel='t [s]', ylabel='J/m', title='(c) energy')
    wall = sgfcase.wall_time(os.path.join(run, 'log.sphGeoFoam'))
    lines.append('cost: %.0f s of sphGeoFoam' % wall)
    ok = True
    name = os.path.basename(run.rstrip('/'))
    variant, _, dx = name.rpartition('-dx')
    if variant.startswith('quietSides'):
        drift = side_drift(run)
        passed = drift <= SIDE_DRIFT
        ok &= passed
        lines.append('quiet side walls at rest (t = %g s): the soil beside them moved %.3f mm from the table, '
                     'at most %.1f mm: %s' % (SETTLED, 1e3 * drift, 1e3 * SIDE_DRIFT, 'PASS' if passed else 'FAIL'))
    guard = GUARD.get((variant, float(dx), round(float(c['Time'][-1]), 1))) if variant else None
    if guard and not sweep:
        T, psa = spectra['acc7']
        u11, T7 = low[-1, 0], T[np.argmax(psa)]
        sgfcase.regression(variant + '.u11', u11)
        sgfcase.regression(variant + '.T7', T7)
        for passed, line in (sgfcase.guard('u11 [m]', u11, guard['u11'], GUARD_TOL_U),
                             sgfcase.guard('T7 [s]', T7, guard['T7'], None, GUARD_TOL_T)):
            ok &= passed
            lines.append(line)
    return sgfcase.finish(fig, ax, lines, ok, os.path.join(run, 'validation', 'modelSlope.png'),
                          result=os.path.join(run, 'validation', 'result.txt'))


def side_drift(run):
    """The largest horizontal displacement, relative to the table (the base layer's mean), of the soil
    that started within 1.5 dx of the quiet side walls, at SETTLED: before the shaking only the static
    free field holds it (zero for rigid walls)."""
    x0 = sgfcase.read_cloud(run, '0')['positions'][:, 0]
    c = sgfcase.read_cloud(run, '%g' % SETTLED)
    y0 = c['positions'][:, 1] - c['displacement'][:, 1]
    d = c['displacement'][:, 0]
    dx = float(sgfcase.entry(os.path.join(run, 'system', 'slope'), 'dx'))
    L = float(sgfcase.entry(os.path.join(run, 'system', 'slope'), 'L'))
    side = (x0 < 1.5 * dx) | (x0 > L - 1.5 * dx)
    return float(np.abs(d[side] - d[y0 < dx].mean()).max())


def newmark(run, args, scale, axis):
    import json
    saved = os.path.join(run, 'validation', 'yieldAcceleration.json')
    if not os.path.exists(saved):
        utility(run, [sys.executable, os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                                   'yieldAcceleration.py'), '.'])
    ky = json.load(open(saved))['ky']
    ky_text = '%.4f' % ky
    out = utility(run, ['newmark'] + args + ['-ky', ky_text, '-scale', '%g' % scale, '-direction', 'normal',
                                             '-name', 'table'])
    d = sgfcase.read_dat(os.path.join(run, 'postProcessing', 'newmark', 'table_ky%s.dat' % ky_text))   # cm
    result = [l for l in out.splitlines() if 'rigid block' in l]
    axis.plot(d[:, 0], -d[:, -1], 'k--', label='Newmark rigid block, k_y %.2f g' % ky)
    return ['Newmark (k_y %.4f g from yieldAcceleration.py): %s' % (ky, result[0] if result else out.strip())]


def transfer_function(run, t, a, axis):
    """|A7(f) / A_table(f)|: Fourier amplitudes of accelerometer 7 and of the table (wallMotion), from
    SETTLED on, smoothed over 0.5 Hz; its two highest peaks between 2 and 40 Hz."""
    table = sgfcase.read_dat_history(run, 'table', 'wallMotion.dat')
    dt = 0.002
    keep = t >= SETTLED
    tu, a7 = uniform(t[keep], a[keep, 1, 0], dt)
    base = np.interp(tu, table[:, 0], table[:, 7])
    f = np.fft.rfftfreq(len(tu), dt)
    smooth = lambda x: np.convolve(np.abs(np.fft.rfft(x)), np.ones(max(1, int(0.5 / f[1]))), 'same')
    ratio = smooth(a7[:, 0]) / np.maximum(smooth(base), 1e-30)
    band = (f >= 2) & (f <= 40)
    axis.plot(f[band], ratio[band], label='|A7 / A_table| (0.5 Hz smoothing)')
    axis.set(xlabel='f [Hz]', ylabel='amplification', title='(a) transfer function, table to accelerometer 7')
    i, _ = find_peaks(ratio[band])
    i = i[np.argsort(ratio[band][i])[::-1]][:2]
    return ['transfer function table -> No. 7: peaks %s' % ', '.join(
        '%.2f Hz (x %.2f)' % (f[band][k], ratio[band][k]) for k in i)]


if __name__ == '__main__':
    sys.exit(main())
