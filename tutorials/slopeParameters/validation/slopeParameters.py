#!/usr/bin/python3
"""slopeParameters: the tables and plots of Chen (2013) Chapter 4's parametric study, from the runs there are.

Each run RUNS/<study>-<value>[-t<endTime>]-dx<dx> is a modelSlope case with its validation/result.txt
(../modelSlope/validation/modelSlope.py). Per study this writes validation/<study>.txt (one row per run)
and validation/<study>.png (potentiometer 11, 1 Hz low-pass from the settled slope, against time; for
the period ratio the permanent displacement against Ts/Tm).

What is compared (README): potentiometer 11's displacement at the run's end (the study's Figs. 4-9 to
4-24 plot it), its spread over a study, (max - min) / max of |u11| (the study: below 13 % for the
viscoplastic spacings, below 8 % over the plastic moduli), and the Newmark rigid block of the same motion
(3.01 cm in Wartman et al. 2001, with c = 2.68 kPa). The period ratio: Ts = 4 H_slide / Vs (Eq. 4-1,
H_slide = 0.26 m) over Tm, the motion's mean period (Eq. 4-3, Rathje & Bray 2000): the study's 0.18 s and
this input's, from motionInfo.

Regression guards (the -coarse runs, dx 2 cm to 10 s, one per study): u11 within GUARD_TOL of GUARD.

Usage: slopeParameters.py [RUNS]   (default runs)
"""
import glob
import os
import re
import subprocess
import sys

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.join(HERE, '..', '..', 'modelSlope', 'validation'))   # modelSlope.py: potentiometers
sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(HERE, '..', '..', '..'),
                                'etc', 'python'))   # etc/python: sgfcase
import modelSlope  # noqa: E402
import sgfcase  # noqa: E402

H_SLIDE = 0.26          # m: the sliding mass's mean height (the study's Fig. 3-16a, Eq. 4-1)
TM_STUDY = 0.18         # s: the study's mean period of its table motion (Section 4.4.3)
RHO_SOFT = 1390.0       # kg/m3
NEWMARK_STUDY = 3.01    # cm: Wartman et al. (2001), rigid block with c = 2.68 kPa
STUDIES = {
    'spacing': ('particle spacing (Section 4.3.1)', 'dx [cm]'),
    'smoothing': ('smoothing length (Section 4.3.2)', 'h / dx'),
    'residual': ('residual strength, c_f 2.68 kPa, Hp -6.5 kPa (Section 4.4.1)', 'c_r [kPa]'),
    'plasticModulus': ('plastic modulus, c_f 2.68, c_r 1.77 kPa (Section 4.4.1)', 'Hp [kPa]'),
    'peak': ('peak strength, c_r 1.77 kPa, Hp -6.5 kPa (Section 4.4.2)', 'c_f [kPa]'),
    'viscous': ('Peirce viscous parameters (Section 4.2)', 'gamma1 / gamma2'),
    'periodRatio': ('shear modulus: the period ratio Ts/Tm (Section 4.4.3)', 'Vs [m/s]'),
}
# Regression guards of the -coarse runs (dx 2 cm to 10 s): potentiometer 11 at the end [m]. The runs are
# deterministic; the tolerance is what 5 % more strength of the soft clay (Allrun -strengthFactor 1.05:
# peak and residual) must break; it breaks every one, by 22 to 51 % (README).
GUARD = {'residual-cr1.40-t10-dx0.02': -0.0051580960,
         'plasticModulus-Hp-26-t10-dx0.02': -0.0157864752,
         'peak-cf1.77-t10-dx0.02': -0.0255477988,
         'viscous-g5-0.2-t10-dx0.02': -0.0056238572,
         'smoothing-rateIndependent-h1.5-t10-dx0.02': -0.0082391630,
         'periodRatio-Vs50-t10-dx0.02': -0.00091234666}
GUARD_TOL = 0.02
COARSE_END, COARSE_DX = '10', 0.02   # Allrun -coarse
NAME = re.compile(r'^(?P<study>[a-zA-Z]+)-(?P<label>.+?)(?:-t(?P<end>[0-9.]+))?(?:-f(?P<factor>[0-9.]+))?'
                  r'-dx(?P<dx>[0-9.]+)$')


def result_of(run):
    """The numbers of one run's validation/result.txt: u11 [cm], its time, Newmark [cm], energy error [%],
    cost [s]; None where the run has no result yet."""
    path = os.path.join(run, 'validation', 'result.txt')
    failed = os.path.join(run, 'validation', 'failed.txt')
    if not os.path.exists(path):
        if os.path.exists(failed):   # Allrun: the run stopped; the reason is its row
            return dict(failed=open(failed).read().strip() or 'sphGeoFoam failed (see its log)', u11=float('nan'),
                        t=float('nan'), newmark=float('nan'), energy=float('nan'), cost=float('nan'))
        return None
    text = open(path).read()
    u = re.search(r'potentiometer No\. 11 \(face\): (-?[0-9.]+) cm at ([0-9.]+) s', text)
    n = re.search(r'rigid block: normal (-?[0-9.e+-]+) cm', text)
    e = re.search(r'error (-?[0-9.e+-]+) % of the input', text)
    c = re.search(r'cost: ([0-9.]+) s', text)
    if not u:
        return None
    tu, _, low = modelSlope.potentiometers(run)   # u11 at full precision (result.txt prints 0.01 cm)
    return dict(u11=100 * low[-1, 0], t=tu[-1], newmark=float(n.group(1)) if n else float('nan'),
                energy=float(e.group(1)) if e else float('nan'), cost=float(c.group(1)) if c else float('nan'))


def particles(run):
    log = os.path.join(run, 'log.setParticles')
    m = re.findall(r'(\d+) soil particles', open(log).read()) if os.path.exists(log) else []
    return int(m[-1]) if m else 0


def axis_value(study, label, dx):
    """The study's x value of a run and the series (model) it belongs to."""
    if study == 'spacing':
        return 100 * dx, label
    if study == 'smoothing':
        model, _, h = label.rpartition('-h')
        return h, model
    if study == 'viscous':
        return label[1:].replace('-', ' / '), 'viscoplastic'
    return re.sub(r'^[a-zA-Z]+', '', label), 'viscoplastic'   # as written (2.10, not 2.1)


def tm_of_input(run):
    """This input's mean period (motionInfo on the table's processed record), in model seconds."""
    args, _, _ = modelSlope.motion_options(run)
    out = subprocess.run([sgfcase.suite_app('motionInfo')] + args + ['-noPlot', '-name', 'slopeParametersTm'], cwd=run,
                         capture_output=True, text=True).stdout
    m = re.search(r'Tm\s+([0-9.eE+-]+) s', out)
    return float(m.group(1)) if m else float('nan')


def number(x):
    """A row's x as a sort key: a number where it reads as one."""
    try:
        return (0, float(x), '')
    except ValueError:
        return (1, 0.0, str(x))


def spread(values):
    a = [abs(v) for v in values]
    return (max(a) - min(a)) / max(a) if len(a) > 1 and max(a) > 0 else float('nan')


def write_study(study, rows, out_dir):
    """rows: (x, series, end, dx, run, result). Writes out_dir/<study>.txt and .png; returns its lines."""
    title, xlabel = STUDIES[study]
    lines = ['# slopeParameters %s: %s' % (study, title),
             '# series x dx[cm] endTime[s] particles u11[cm] Newmark[cm] energyError[%] cost[s] run']
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(figsize=(7, 4.4))
    tm = None
    for x, series, end, dx, run, r in sorted(rows, key=lambda q: (q[1], number(q[0]), -q[3])):
        if 'failed' in r:
            lines.append('%s %s %g %g %d failed: %s %s' % (series, x, 100 * dx, end, particles(run), r['failed'], run))
            continue
        lines.append('%s %s %g %g %d %.4f %.2f %.3g %.0f %s' % (series, x, 100 * dx, end, particles(run), r['u11'],
                                                                r['newmark'], r['energy'], r['cost'], run))
        if study != 'periodRatio':
            tu, _, low = modelSlope.potentiometers(run)
            ax.plot(tu, 100 * low[:, 0], label='%s %s %s%s%s' % (
                series, xlabel.split(' [')[0], x, '' if study == 'spacing' else ', dx %g cm' % (100 * dx),
                '' if end == 32 else ', to %g s (the coarse test)' % end))
    for series in sorted({q[1] for q in rows}):
        for key in sorted({(q[2], q[3]) for q in rows if q[1] == series}):
            same = [q for q in rows if q[1] == series and (q[2], q[3]) == key and study != 'spacing']
            if study == 'spacing':
                same = [q for q in rows if q[1] == series and q[2] == key[0]]
            same = [q for q in same if 'failed' not in q[5]]
            if len(same) > 1:
                lines.append('spread %s (endTime %g s%s): |u11| from %.3f to %.3f cm, (max - min) / max = %.1f %%' % (
                    series, key[0], '' if study == 'spacing' else ', dx %g cm' % (100 * key[1]),
                    min(abs(q[5]['u11']) for q in same), max(abs(q[5]['u11']) for q in same),
                    100 * spread([q[5]['u11'] for q in same])))
    done = [q for q in rows if 'failed' not in q[5]]
    done = [q for q in done if q[2] == 32] or done   # the whole motion's runs, where there are any
    if study == 'periodRatio' and done:
        tm = tm_of_input(done[0][4])
        pts = sorted((4 * H_SLIDE / float(q[0]), -q[5]['u11'], q[5]['newmark']) for q in done)
        for ts, u, _ in pts:
            lines.append('Ts %.4f s: Ts/Tm %.3f (the study\'s Tm %g s), %.3f (this input\'s Tm %.3f s); '
                         'displacement %.3f cm' % (ts, ts / TM_STUDY, TM_STUDY, ts / tm, tm, u))
        ax.semilogx([p[0] / TM_STUDY for p in pts], [p[1] for p in pts], 'o-',
                    label='SPH, potentiometer 11 (Ts over the study\'s Tm %g s)' % TM_STUDY)
        ax.semilogx([p[0] / tm for p in pts], [p[1] for p in pts], 's--', mfc='none',
                    label='the same over this input\'s Tm %.2f s' % tm)
        ax.axhline(pts[0][2], color='k', lw=0.8, label='Newmark rigid block, this input (%.2f cm)' % pts[0][2])
        ax.axhline(NEWMARK_STUDY, color='k', ls=':', lw=0.8, label='Wartman et al. 2001 (3.01 cm)')
        ax.set(xlabel='period ratio Ts / Tm', ylabel='permanent displacement away from the slope [cm]')
    else:
        newmark = max((q[5]['newmark'] for q in rows if 'failed' not in q[5]), default=float('nan'))
        ax.axhline(-newmark, color='k', lw=0.8, ls=':', label='Newmark rigid block (%.2f cm)' % newmark)
        ax.set(xlabel='t [s]', ylabel='potentiometer 11, horizontal [cm]')
    ax.set_title('slopeParameters: %s' % title, fontsize=9)
    sgfcase.finish(fig, [ax], lines, True, os.path.join(out_dir, study + '.png'),
                   result=os.path.join(out_dir, study + '.txt'))
    return lines


def main():
    runs = sys.argv[1] if len(sys.argv) > 1 else 'runs'
    out_dir = os.path.join(HERE)
    found, ok, guards, perturbed = {}, True, [], []
    for run in sorted(glob.glob(os.path.join(runs, '*-dx*'))):
        m = NAME.match(os.path.basename(run))
        r = result_of(run) if m else None
        if not m or m.group('study') not in STUDIES or r is None:
            continue
        dx = float(m.group('dx'))
        name = os.path.basename(run)
        coarse = m.group('end') == COARSE_END and dx == COARSE_DX
        if m.group('factor'):   # -strengthFactor: the guards' sensitivity, not a study's row
            if coarse:
                base = name.replace('-f' + m.group('factor'), '')
                u, want = r['u11'] / 100, GUARD.get(base)
                perturbed.append('%s: u11 %.5g m, %+.1f %% from the guard\'s %s: %s' % (
                    name, u, 100 * (u / want - 1) if want else float('nan'), want,
                    'breaks it' if want and abs(u - want) > GUARD_TOL * abs(want) else 'within it'))
            continue
        x, series = axis_value(m.group('study'), m.group('label'), dx)
        end = float(m.group('end') or 32)   # Allrun: a run to another end has -t<end> in its name
        found.setdefault(m.group('study'), []).append((x, series, end, dx, run, r))
        if coarse:     # a -coarse run: its guard
            u = r['u11'] / 100
            sgfcase.regression(name + '.u11', u)
            passed, line = sgfcase.guard(name + ' u11 [m]', u, GUARD.get(name), GUARD_TOL)
            ok &= passed
            guards.append(line)
    if not found:
        print('no runs with results under %s: run ./Allrun -<study> (./Allrun without options lists them)' % runs)
        return 1
    for study, rows in found.items():
        write_study(study, rows, out_dir)
    if perturbed:
        print('\n'.join(['the guards with the soft clay\'s strengths changed (-strengthFactor):'] + perturbed))
    if guards:
        guards.append('overall: %s' % ('PASS' if ok else 'FAIL'))
        with open(os.path.join(out_dir, 'coarse.txt'), 'w') as f:
            f.write('\n'.join(guards) + '\n')
        print('\n'.join(guards))
    return 0 if ok else 1


if __name__ == '__main__':
    sys.exit(main())
