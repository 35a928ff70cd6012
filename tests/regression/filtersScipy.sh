#!/bin/bash
# Record processing and spectra against Debian's scipy/numpy on the Port Island record
# (tutorials/newmarkKobe/constant/motions, dt 0.01 s), each to 1e-6 of the peak:
#   - Butterworth high- and low-pass, orders 4 and 5, causal (scipy.signal.sosfilt) and zero
#     phase (sosfiltfilt with its default odd padding), butter(..., fs=100, output='sos');
#   - baseline correction: numpy.polyfit of the trapezoidal velocity, its derivative subtracted;
#   - the processing chain of the newmarkKobe tutorial, then PGA, PGV, Arias, Tm (numpy.fft);
#   - response spectrum (5 %) at five periods against scipy.signal.lsim (exact for
#     piecewise-linear input);
#   - a 60 Hz low-pass (above the 50 Hz Nyquist) is refused with a message naming Nyquist.
set -u
. "$(dirname "$0")/caseTools.bash"
for app in motionInfo responseSpectrum; do command -v $app > /dev/null || { echo "SKIP: $app not built"; exit 77; }; done
/usr/bin/python3 -c 'import scipy.signal' 2> /dev/null || { echo "SKIP: Debian's python3-scipy is missing"; exit 77; }
record=$SGF_SOURCE_DIR/tutorials/newmarkKobe/constant/motions/RSN1114_KOBE_H1.txt
work=$(mktemp -d /tmp/sgf-test.XXXXXX)
trap 'rm -rf "$work"' EXIT
cd "$work" || exit 1
run() {  # run NAME OPTIONS...: motionInfo's processed acceleration saved as NAME.dat
    local name=$1; shift
    motionInfo -record "$record" -dt 0.01 -noPlot "$@" > "log.$name" 2>&1 || { cat "log.$name"; exit 1; }
    cp postProcessing/motionInfo/RSN1114_KOBE_H1.dat "$name.dat"
    cp postProcessing/motionInfo/RSN1114_KOBE_H1.measures "$name.measures"
}
run hp4zero -highpass 0.5
run hp4causal -highpass 0.5 -causal both
run lp4zero -lowpass 25
run lp5causal -lowpass 10 -filterOrder 5 -causal lowpass
run hp5zero -highpass 1 -filterOrder 5
run baseline -baseline 2
run chain -baseline 2 -highpass 0.5 -lowpass 25
responseSpectrum -record "$record" -dt 0.01 -periods 0.1:0.3:1.3 -noPlot > log.spectrum 2>&1 || { cat log.spectrum; exit 1; }
if motionInfo -record "$record" -dt 0.01 -lowpass 60 > log.nyquist 2>&1; then
    echo "FAIL: a 60 Hz low-pass at dt 0.01 s was accepted"; exit 1
fi
grep -q "Nyquist" log.nyquist || { echo "FAIL: the 60 Hz error does not name Nyquist:"; cat log.nyquist; exit 1; }

/usr/bin/python3 - "$record" <<'END'
import sys
import numpy as np
import scipy.signal as ss
x = np.loadtxt(sys.argv[1]); dt = 0.01; g = 9.80665; t = np.arange(len(x)) * dt
bad = 0
def check(name, ours, ref):
    global bad
    err = np.abs(ours - ref).max() / np.abs(ref).max()
    ok = err <= 1e-6
    bad += not ok
    print('%-10s %-40s error %.2e of the peak %s' % ('ok' if ok else 'FAIL', name, err, '' if ok else '> 1e-6'))
def ours(name):
    return np.loadtxt(name + '.dat')
def measures(name):
    out = {}
    for line in open(name + '.measures'):
        if not line.startswith('//'):
            k, v = line.split(';')[0].split()
            out[k] = float(v)
    return out
def butter(order, f, band):
    return ss.butter(order, f, band, fs=1 / dt, output='sos')
cases = {'hp4zero': (butter(4, 0.5, 'highpass'), True), 'hp4causal': (butter(4, 0.5, 'highpass'), False),
         'lp4zero': (butter(4, 25, 'lowpass'), True), 'lp5causal': (butter(5, 10, 'lowpass'), False),
         'hp5zero': (butter(5, 1, 'highpass'), True)}
for name, (sos, zero) in cases.items():
    ref = ss.sosfiltfilt(sos, x) if zero else ss.sosfilt(sos, x)
    check(name + (' sosfiltfilt' if zero else ' sosfilt'), ours(name)[:, 1], ref)
def baseline(a):
    v = np.concatenate([[0], np.cumsum(0.5 * dt * (a[1:] + a[:-1]))])
    return a - np.polyval(np.polyder(np.polyfit(t, v, 2)), t)
check('baseline (polyfit of velocity, order 2)', ours('baseline')[:, 1], baseline(x))
a = ss.sosfiltfilt(butter(4, 25, 'lowpass'), ss.sosfiltfilt(butter(4, 0.5, 'highpass'), baseline(x)))
c = ours('chain')
check('chain: acceleration', c[:, 1], a)
v = np.concatenate([[0], np.cumsum(0.5 * dt * (a[1:] + a[:-1]))]) * g
check('chain: velocity', c[:, 2], v)
m = measures('chain')
C = np.abs(np.fft.rfft(a)); f = np.fft.rfftfreq(len(a), dt); band = (f >= 0.25) & (f <= 20)
tm = np.sum(C[band] ** 2 / f[band]) / np.sum(C[band] ** 2)
arias = np.pi / (2 * g) * np.sum(0.5 * dt * ((a[1:] * g) ** 2 + (a[:-1] * g) ** 2))
for key, ref in (('PGA', np.abs(a).max()), ('PGV', np.abs(v).max()), ('AriasIntensity', arias), ('Tm', tm)):
    check('chain: ' + key, np.array([m[key]]), np.array([ref]))
spec = np.loadtxt('postProcessing/responseSpectrum/RSN1114_KOBE_H1.dat')
psa = []
for T in spec[:, 0]:
    w = 2 * np.pi / T
    _, y, _ = ss.lsim(([-1.0], [1.0, 2 * 0.05 * w, w * w]), x * g, t)
    psa.append(w * w * np.abs(y).max() / g)
check('PSA at %s s (lsim)' % ' '.join('%g' % T for T in spec[:, 0]), spec[:, 3], np.array(psa))
sys.exit(1 if bad else 0)
END
