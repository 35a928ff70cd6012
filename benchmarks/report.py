#!/usr/bin/python3
"""Turn benchmarks/run results into docs/performance.md."""
import os
import re
import subprocess
import sys

rows = [l.rstrip('\n').split('|') for l in open(sys.argv[1]) if l.strip()]
out = sys.argv[2]
cpu = subprocess.run(['sh', '-c', "lscpu | sed -n 's/^Model name: *//p'"], capture_output=True, text=True).stdout.strip()
rev = subprocess.run(['git', 'rev-parse', '--short', 'HEAD'], capture_output=True, text=True).stdout.strip()
print('# Performance\n')
print('Produced by `benchmarks/run` (commit %s) on %s, 2 cores, `OMP_NUM_THREADS` as listed.' % (rev, cpu or 'this machine'))
print('Rates are soil particle-steps per second (wall particles are extra work, listed). Phase times are')
print('the solver\'s own end-of-run summary. Cases: `benchmarks/cases/`.\n')
print('| case | threads | soil particles | wall particles | steps | wall [s] | M particle-steps/s | per core | thread efficiency |')
print('|---|---|---|---|---|---|---|---|---|')
rate1 = {}
for name, th, steps, nwall, phases in rows:
    s, n, w = steps.split()
    r = int(s) * int(n) / float(w) / 1e6
    th = int(th)
    if th == 1:
        rate1[name] = r
    eff = '%.0f %%' % (100 * r / (2 * rate1[name])) if th == 2 and name in rate1 else ''
    print('| %s | %d | %s | %s | %s | %.2f | %.2f | %.2f | %s |' % (name, th, n, nwall, s, float(w), r, r / th, eff))
print('\n## Where the time goes\n')
for name, th, steps, nwall, phases in rows:
    print('- %s, %s thread(s): %s' % (name, th, phases))
anchor = [r for r in rows if r[0] == 'anchorColumnCollapse']
if anchor:
    log = os.path.join(out, 'anchorColumnCollapse-2', 'log.sphGeoFoam')
    w = float(anchor[0][2].split()[2])
    print('\n## Anchor scene\n')
    print('SPHinXsys `test_2d_column_collapse` (0.2 m x 0.1 m, dx 2 mm, 5 000 particles, 0.8 s) takes 210 s on this')
    print('machine class (issue #2). sphGeoFoam: **%.1f s** wall on 2 threads (target <= 70 s).' % w)
print('\nReproduce: `./Allwmake && source etc/bashrc && benchmarks/run` (`-quick` skips the 1e6 point and the anchor run).')
print('\nNotes: the machine is a shared 2-vCPU VM; short runs (a few seconds) vary by +-30 % from run to run,')
print('so the longer runs (the anchor scene, 87 k steps) are the reliable figures. "other" in the scaling')
print('runs is reading the start folder and writing the end state, paid once per run.')
