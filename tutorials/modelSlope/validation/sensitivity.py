#!/usr/bin/python3
"""modelSlope -sensitivity: the slope's displacement and Newmark's against the record's amplitude and time
factors (README, "The input motion"). Reads the runs runs/viscoplastic-a<scale>-t<timeScale>-dx<dx>/
written by Allrun -sensitivity (each with its validation/result.txt from modelSlope.py).

Writes validation/sensitivity.txt and validation/sensitivity.png.   Usage: sensitivity.py RUNS
"""
import glob
import os
import re
import sys

sys.path.insert(0, os.path.join(os.environ.get('SGF_PROJECT_DIR') or os.path.join(
    os.path.dirname(os.path.abspath(__file__)), '..', '..', '..'), 'etc', 'python'))   # etc/python: sgfcase
import sgfcase  # noqa: E402


def main():
    runs = sys.argv[1] if len(sys.argv) > 1 else 'runs'
    rows = []
    for run in glob.glob(os.path.join(runs, 'viscoplastic-a*-t*-dx*')):
        scale, time_scale, dx = re.match(r'.*-a([0-9.]+)-t([0-9.]+)-dx([0-9.]+)$', run).groups()
        text = open(os.path.join(run, 'validation', 'result.txt')).read()
        u = re.search(r'potentiometer No\. 11 \(face\): (-?[0-9.]+) cm at ([0-9.]+) s', text)
        n = re.search(r'rigid block: normal (-?[0-9.e+-]+) cm', text)
        rows.append((float(time_scale), float(scale), float(dx), float(u.group(1)), float(u.group(2)),
                     float(n.group(1))))
    if not rows:
        print('no runs under %s: run ./Allrun -sensitivity' % runs)
        return 1
    rows.sort()
    lines = ['# modelSlope -sensitivity: potentiometer 11 (1 Hz low-pass) and the Newmark block, per input',
             '# timeScale recordScale dx[m] u11[cm] at_t[s] Newmark[cm] u11/Newmark']
    for f, a, dx, u, t, nm in rows:
        lines.append('%g %g %g %.2f %.1f %.2f %s' % (f, a, dx, u, t, nm, '%.2f' % (-u / nm) if nm > 0 else '-'))
    plt = sgfcase.pyplot()
    fig, ax = plt.subplots(figsize=(6, 4))
    for f in sorted({r[0] for r in rows}):
        pts = [r for r in rows if r[0] == f]
        ax.plot([r[1] for r in pts], [-r[3] for r in pts], 'o-', label='SPH, potentiometer 11, time factor %g' % f)
        ax.plot([r[1] for r in pts], [r[5] for r in pts], 's--', mfc='none', label='Newmark, time factor %g' % f)
    ax.set(xlabel='amplitude factor on the record', ylabel='displacement away from the slope [cm]',
           title='modelSlope: sensitivity to the input (dx %g cm)' % (100 * rows[0][2]))
    return sgfcase.finish(fig, [ax], lines, True, os.path.join('validation', 'sensitivity.png'),
                          result=os.path.join('validation', 'sensitivity.txt'))


if __name__ == '__main__':
    sys.exit(main())
