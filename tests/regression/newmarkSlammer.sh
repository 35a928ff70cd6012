#!/bin/bash
# The newmark utility against SLAMMER 1.1: every rigid-block case of SLAMMER's verification results
# (tests/data/newmark/slammer_results.json.gz) for the two shipped motions, TAK-090 and BCR-230
# (5 cases each, both directions), scaled by the records' database PGA as SLAMMER does. Each
# displacement must be within max(0.1 % of it, 2e-5 cm) of SLAMMER's (printed to 1e-5 cm).
set -u
. "$(dirname "$0")/caseTools.bash"
command -v newmark > /dev/null || { echo "SKIP: newmark is not built"; exit 77; }
data=$SGF_SOURCE_DIR/tests/data/newmark
work=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
/usr/bin/python3 - "$data" <<'END'
import gzip, json, subprocess, sys
data = sys.argv[1]
files = {'TAK-090': ('pySLAMMER_Kobe_1995_TAK-090.csv', 0.616),
         'BCR-230': ('pySLAMMER_Imperial_Valley_1979_BCR-230.csv', 0.775)}
results = json.load(gzip.open(data + '/slammer_results.json.gz'))['analyses']
cases = [a for a in results if a['analysis']['method'] == 'rigid'
         and a['ground_motion_parameters']['record_station'] in files]
bad = 0
for a in cases:
    station = a['ground_motion_parameters']['record_station']
    name, pga = files[station]
    target, ky = a['ground_motion_parameters']['target_pga_g'], a['site_parameters']['ky_g']
    out = subprocess.run(['newmark', '-record', data + '/' + name, '-ky', str(ky), '-pga', str(target),
                          '-recordPga', str(pga)], capture_output=True, text=True)
    if out.returncode != 0:
        print(out.stdout, out.stderr); sys.exit(1)
    last = out.stdout.strip().splitlines()[-1].split()   # rigid block: normal D1 cm, inverse D2 cm
    ours = {'normal': float(last[3]), 'inverse': float(last[6])}
    for d in ('normal', 'inverse'):
        ref = a['results'][d + '_displacement_cm']
        tol = max(1e-3 * abs(ref), 2e-5)
        ok = abs(ours[d] - ref) <= tol
        bad += not ok
        print('%s PGA %.2f g, ky %.2f g, %-7s: %12.5f cm, SLAMMER %12.5f cm  %s'
              % (station, target, ky, d, ours[d], ref, 'ok' if ok else 'FAIL'))
print('%d cases, %d displacements, %d outside max(0.1 %%, 2e-5 cm)' % (len(cases), 2 * len(cases), bad))
sys.exit(1 if bad or len(cases) != 10 else 0)
END
