"""The tables of benchmarks/stableStep/run: python3 report.py OUT [MARKDOWN]

OUT holds scripts.txt (integrator maxCo script exit seconds), runs.txt (one line per sphGeoFoam
run: integrator maxCo script rc RC steps N WALL courant C force F) and logs/<integrator>-<maxCo>-<script>.log
(the script's output, with its REGRESSION lines and its PASS/FAIL lines).
"""
import os
import sys


def regression_values(log):
    vals = {}
    for line in open(log, errors='replace'):
        w = line.split()
        if len(w) == 3 and w[0] == 'REGRESSION':
            vals[w[1]] = float(w[2])
    return vals


def failed_lines(log):
    return [line.strip() for line in open(log, errors='replace') if 'FAIL' in line and not line.startswith('REGRESSION')]


def main():
    out, md = sys.argv[1], (sys.argv[2] if len(sys.argv) > 2 else '')
    scripts = [line.split() for line in open(os.path.join(out, 'scripts.txt'))]
    runs = [line.split() for line in open(os.path.join(out, 'runs.txt'))]
    settings = list(dict.fromkeys((s[0], s[1]) for s in scripts))
    ref = settings[0]
    rows, notes = [], []
    largest = {}
    for name in dict.fromkeys(s[2] for s in scripts):
        base = regression_values(os.path.join(out, 'logs', '%s-%s-%s.log' % (ref[0], ref[1], name)))
        for integ, co in settings:
            rec = [s for s in scripts if s[:3] == [integ, co, name]]
            if not rec:
                continue
            rc, secs = rec[0][3], rec[0][4]
            log = os.path.join(out, 'logs', '%s-%s-%s.log' % (integ, co, name))
            vals = regression_values(log)
            worst, which = 0.0, ''
            for k, v in vals.items():
                if k in base:
                    d = abs(v - base[k]) / max(abs(base[k]), 1e-300)
                    if d >= worst:
                        worst, which = d, k
            mine = [r for r in runs if r[:3] == [integ, co, name]]
            steps = sum(int(r[6]) for r in mine)
            wall = sum(float(r[7]) for r in mine)
            crashed = sum(r[4] != '0' for r in mine)
            force = sum(int(r[11]) for r in mine)
            courant = sum(int(r[9]) for r in mine)
            verdict = {'0': 'pass', '77': 'skipped'}.get(rc, 'FAIL')
            if crashed:
                verdict += ' (%d solver run%s failed)' % (crashed, 's' if crashed > 1 else '')
            if rc not in ('0', '77'):
                notes.append('%s, %s, maxCo %s: %s' % (name, integ, co, '; '.join(failed_lines(log)[:3]) or 'exit %s' % rc))
            limiter = 'force %d %%' % round(100 * force / max(force + courant, 1)) if force else 'Courant'
            rows.append([name, integ, co, verdict, ('%.3g %% (%s)' % (100 * worst, which)) if which else '-',
                         str(steps), '%.0f' % wall, secs, limiter])
            key = (name, integ)
            ok = rc == '0' and not crashed
            if key not in largest:
                largest[key] = [None, True]
            if ok and largest[key][1]:
                largest[key][0] = co
            else:
                largest[key][1] = False
    cols = ['script', 'integrator', 'maxCo', 'guard', 'largest change of a regression value',
            'steps', 'solver wall [s]', 'script [s]', 'limiter (progress lines)']
    summary_cols = ['script', 'integrator', 'largest maxCo passing (and every smaller one)']
    summary = [[k[0], k[1], v[0] or 'none'] for k, v in largest.items()]
    head = 'Reference: %s at maxCo %s. Logs: %s' % (ref[0], ref[1], out)

    def table(c, r):
        w = [max(len(x), *(len(y[k]) for y in r)) if r else len(x) for k, x in enumerate(c)]
        return '\n'.join('  '.join(x.ljust(w[k]) for k, x in enumerate(y)).rstrip() for y in [c] + r)

    print(head)
    print(table(cols, rows))
    print()
    print(table(summary_cols, summary))
    for n in notes:
        print(n)
    if md:
        with open(md, 'w') as f:
            f.write('# The stable step against the coarse answers (`benchmarks/stableStep/run`)\n\n%s\n\n' % head)
            for c, r in ((cols, rows), (summary_cols, summary)):
                f.write('| ' + ' | '.join(c) + ' |\n|' + '---|' * len(c) + '\n')
                f.write(''.join('| ' + ' | '.join(y) + ' |\n' for y in r) + '\n')
            f.write(''.join('- %s\n' % n for n in notes))
        print('Wrote', md)


if __name__ == '__main__':
    main()
