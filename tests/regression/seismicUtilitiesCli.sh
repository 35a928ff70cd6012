#!/bin/bash
# The seismic utilities as a user meets them: -help exits 0; each bad input exits 1 with a message
# naming the option or file:line and what was expected, and writes nothing; a probe history
# (OpenFOAM probe format, a vector a probe) gives the same spectrum as the same samples as a
# time-value record.
set -u
. "$(dirname "$0")/caseTools.bash"
for app in motionInfo responseSpectrum newmark; do command -v $app > /dev/null || { echo "SKIP: $app"; exit 77; }; done
record=$SGF_SOURCE_DIR/tutorials/newmarkKobe/constant/motions/RSN1114_KOBE_H1.txt
work=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
fail=0
for app in motionInfo responseSpectrum newmark; do
    $app -help > log.help 2>&1 && grep -q -- "-highpass" log.help || { echo "FAIL: $app -help"; cat log.help; fail=1; }
done
printf '0 0.1\n0.01 0.2\n0.03 x\n' > bad.txt
printf '0 0.1\n0.01 0.2\n0.025 0.3\n' > uneven.txt
refuse() {  # refuse "EXPECTED TEXT" APP ARGS...: exit 1, the text in the message, nothing written
    local want=$1; shift
    rm -rf postProcessing
    if "$@" > log.refuse 2>&1; then echo "FAIL: accepted: $*"; fail=1; return; fi
    grep -qF -- "$want" log.refuse || { echo "FAIL: '$want' not in the message of: $*"; cat log.refuse; fail=1; }
    [ ! -e postProcessing ] || { echo "FAIL: wrote postProcessing after an error: $*"; fail=1; }
    echo "refused: $* -> $(grep -v '^$' log.refuse | grep -v FATAL | head -1)"
}
refuse "Nyquist" motionInfo -record "$record" -dt 0.01 -lowpass 60
refuse "give the step (-dt" motionInfo -record "$record"
refuse "bad.txt:3" motionInfo -record bad.txt
refuse "uneven.txt:3" responseSpectrum -record uneven.txt
refuse "cannot open" newmark -record nothere.txt -ky 0.1
refuse "-periods '1:0:3'" responseSpectrum -record "$record" -dt 0.01 -periods 1:0:3
refuse "-probe needs -column" responseSpectrum -probe x
refuse "expected highpass, lowpass or both" motionInfo -record "$record" -dt 0.01 -highpass 1 -causal sideways
refuse "order 1 fitted to the displacement" motionInfo -record "$record" -dt 0.01 -baseline 1 -baselineFit displacement
refuse "fit in the record" newmark -record "$record" -dt 0.01 -ky 0.1 -taper 30
refuse "unknown option '-bogus'" motionInfo -record "$record" -dt 0.01 -bogus
refuse "damping" responseSpectrum -record "$record" -dt 0.01 -damping 1.5
# a probe file: two probes, vectors; column 5 is probe 1's y, in m/s^2
/usr/bin/python3 - "$record" <<'END'
import sys
a = [float(l) for l in open(sys.argv[1])][:1500]
with open('acceleration', 'w') as f, open('same.txt', 'w') as g:
    f.write('# Probe 0 (0 0 0)\n# Probe 1 (0.1 0 0)\n#    Time\n')
    for k, v in enumerate(a):
        f.write('%.10g (0 0 0) (1 %.10g 0)\n' % (0.01 * k, v * 9.80665))
        g.write('%.10g %.10g\n' % (0.01 * k, v))
END
responseSpectrum -probe acceleration -column 5 -name probe -noPlot > log.probe 2>&1 || { cat log.probe; exit 1; }
responseSpectrum -record same.txt -name record -noPlot > log.record 2>&1 || { cat log.record; exit 1; }
/usr/bin/python3 - <<'END' || fail=1
import numpy as np
p = np.loadtxt('postProcessing/responseSpectrum/probe.dat'); r = np.loadtxt('postProcessing/responseSpectrum/record.dat')
err = np.abs(p[:, 1:] - r[:, 1:]).max() / np.abs(r[:, 1:]).max()
print('probe history against the same record: largest difference %.2e of the peak' % err)
raise SystemExit(0 if p.shape == r.shape and err < 1e-8 else 1)
END
exit $fail
