#!/usr/bin/python3
"""The energy a Lysmer-Kuhlemeyer boundary reflects from a plane wave, in the continuum (docs/theory.md §8.5).

An elastic half-space y > 0 (speeds cp, cs, density rho) ends at y = 0 on dashpots that put the traction
t = -rho cp v_n n - rho cs (v - v_n n) on it (Lysmer & Kuhlemeyer 1969, with their a = b = 1). With the
outward normal n = (0, -1) that is sigma_yy = rho cp v_y and sigma_xy = rho cs v_x on y = 0.
A plane P or SV wave comes down at the angle theta from the normal, u = A d exp(i w (p x - eta y - t)),
with the horizontal slowness p = sin(theta)/c. It sends back an upgoing P and an upgoing SV wave of the
same p, with vertical slownesses eta_P = sqrt(1/cp^2 - p^2) and eta_S = sqrt(1/cs^2 - p^2). Either can be
imaginary past the critical angle; the wave is then evanescent and carries no energy away.
A plane wave u = A a exp(i w (s . x - t)) has the stress
sigma = i w A (lambda (s . a) I + G (a s^T + s a^T)).
Its polarisation a is s cp for P and (eta, -p) cs for SV; both are unit vectors when real. The two
boundary conditions, written for the incident wave plus the two reflected ones, give a 2 x 2 system for
the reflected amplitudes. The energy flux through y = 0 of a wave of amplitude A is proportional to
rho w^2 |A|^2 c cos(angle) / 2. So the reflected fractions are
    R_P = |A_P|^2 cp cos(theta_P) / (c cos(theta)),   R_S = |A_S|^2 cs cos(theta_S) / (c cos(theta)).
They do not depend on the frequency: the dashpots are matched to the medium at every frequency.
Self-test (`lysmerKuhlemeyer.py`):
- no dashpots (a free surface) reflects everything;
- dashpots of half the impedance reflect ((1 - 1/2)/(1 + 1/2))^2 = 1/9 at normal incidence;
- the matched ones reflect nothing there.
"""
import numpy as np


def reflection(wave, theta_deg, cp, cs, rho=1.0, impedance=1.0):
    """(R_P, R_S): the fractions of the incident energy flux that come back as P and as SV, for a plane
    wave of type `wave` ('P' or 'S') incident at theta_deg from the normal. `impedance` scales both
    dashpots (1: Lysmer-Kuhlemeyer's a = b = 1; 0: a free surface)."""
    G = rho * cs ** 2
    lam = rho * cp ** 2 - 2 * G
    theta = np.radians(theta_deg)
    c_in = cp if wave == 'P' else cs
    p = np.sin(theta) / c_in
    eta = {}
    for kind, c in (('P', cp), ('S', cs)):
        e = np.sqrt(complex(1 / c ** 2 - p ** 2))
        eta[kind] = e if e.imag >= 0 else -e          # an evanescent wave decays into y > 0

    def plane_wave(kind, up):
        e = eta[kind] if up else -eta[kind]
        s = np.array([p, e])
        return s, (s * cp if kind == 'P' else np.array([e, -p]) * cs)

    def residual(s, a):   # sigma_yy - rho cp v_y and sigma_xy - rho cs v_x, less the common factor i w A
        return np.array([lam * (s @ a) + 2 * G * a[1] * s[1] + impedance * rho * cp * a[1],
                         G * (a[0] * s[1] + a[1] * s[0]) + impedance * rho * cs * a[0]])

    M = np.column_stack([residual(*plane_wave('P', True)), residual(*plane_wave('S', True))])
    amplitude = np.linalg.solve(M, -residual(*plane_wave(wave, False)))
    incident = c_in * np.cos(theta)

    def flux(kind, A):
        c = cp if kind == 'P' else cs
        if abs(eta[kind].imag) > 1e-12 * abs(eta[kind]):
            return 0.0
        return abs(A) ** 2 * c * (eta[kind].real * c) / incident   # eta c = cos of its angle

    return flux('P', amplitude[0]), flux('S', amplitude[1])


def total(wave, theta_deg, cp, cs):
    return sum(reflection(wave, theta_deg, cp, cs))


if __name__ == '__main__':
    cp, cs = 1970.0, 993.0
    for w in 'PS':
        for t in (10.0, 30.0, 50.0, 70.0):
            assert abs(sum(reflection(w, t, cp, cs, impedance=0.0)) - 1) < 1e-12, (w, t)
        assert abs(total(w, 0.0, cp, cs)) < 1e-20
        assert abs(sum(reflection(w, 0.0, cp, cs, impedance=0.5)) - 1 / 9) < 1e-12
    print('lysmerKuhlemeyer.py: free surface 1, half impedance 1/9, matched 0 at normal incidence: ok')
    print('%6s %10s %10s' % ('theta', 'R (P)', 'R (S)'))
    for t in (0, 15, 30, 45, 60, 75):
        print('%6d %10.5f %10.5f' % (t, total('P', t, cp, cs), total('S', t, cp, cs)))
