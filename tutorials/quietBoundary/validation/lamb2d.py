#!/usr/bin/env python3
r"""
lamb2d.py -- reference solution of the 2-D (plane-strain) Lamb problem:
vertical line load on the free surface of a homogeneous, isotropic, linear
elastic half-space; surface displacements at horizontal distance x.

Run the self-test with      /usr/bin/python3 lamb2d.py --selftest   (~25 s)
   (add --strict for an extra ~1 min independent check with a 3 us filter)
Draw the example plot with  /usr/bin/python3 lamb2d.py --plot /tmp/lamb_example.png
(only numpy, scipy and -- for the plot -- matplotlib are used).

===========================================================================
1. Problem, units, sign conventions
===========================================================================
SI units throughout: x [m], t [s], rho [kg/m^3], K, G [Pa],
line load F [N/m] (force per unit length in the out-of-plane direction),
strip pressure p [Pa], displacements [m].

Half-space z >= 0, z measured DOWNWARD (into the solid); x horizontal.
Plane strain.  Load on the surface z = 0:

    sigma_zz(x, 0, t) = -F(t) delta(x),   sigma_xz(x, 0, t) = 0,

i.e. F > 0 is a compressive force pushing DOWN into the solid (a "footing"
load).  Displacement components returned:

    u_z > 0  : downward, into the solid (same sense as a positive load)
    u_x > 0  : in the +x direction, i.e. AWAY from the load for a receiver
               at x > 0 (u_z is even in x, u_x is odd in x).

    lambda = K - 2G/3,  cp = sqrt((K + 4G/3)/rho),  cs = sqrt(G/rho),
    nu = (3K - 2G) / (2(3K + G)),   slownesses sp = 1/cp, ss = 1/cs,
    sR = 1/cR = Rayleigh slowness (real root > ss of R(p) below).

===========================================================================
2. Transform-domain solution (derived here; standard, cf. Achenbach 1973)
===========================================================================
Potentials  u_x = phi_,x - psi_,z ,  u_z = phi_,z + psi_,x .
One-sided Laplace transform in t (parameter s > 0) and the two-sided
transform of de Hoop in x,  f~(p) = int f(x) exp(+s p x) dx, with inverse
f(x) = (s / 2 pi i) int_{Br} f~(p) exp(-s p x) dp  (Br = imaginary p axis).
Then d/dx -> -s p, and the decaying solutions are phi~ = A exp(-s g_p z),
psi~ = B exp(-s g_s z), with  g_a(p) = sqrt(s_a^2 - p^2), Re g_a >= 0.
Using lambda sp^2 = G (ss^2 - 2 sp^2):

  sigma~_zz/(G s^2) = (ss^2 - 2p^2) A + 2 p g_s B      = -F^(s)/(G s^2)
  sigma~_xz/(G s^2) = 2 p g_p A + (2p^2 - ss^2) B      = 0

  =>  u~_z(p, z=0) = F^(s)/(G s) * W_z(p),   W_z = ss^2 g_p / R(p)
      u~_x(p, z=0) = F^(s)/(G s) * W_x(p),   W_x = p (ss^2 - 2p^2 - 2 g_p g_s) / R(p)
      R(p) = (ss^2 - 2p^2)^2 + 4 p^2 g_p g_s            (Rayleigh function).

(The self-test re-derives the same surface response by a completely
independent route -- direct numerical solution of the 2x2 traction system
for P and S plane waves in displacement form -- and compares.)

===========================================================================
3. Cagniard-de Hoop inversion at the surface (derived here)
===========================================================================
At z = 0 the Cagniard path is the real p axis itself, t = p x (x > 0).
The Bromwich contour is folded onto both lips of the branch cut
p in (sp, inf); since W(conj p) = conj W(p),

    u^(x, s) = (F^(s)/G) (1/pi) int_{sp}^{inf} Im W(p + i0) exp(-s p x) dp

so that the IMPULSE response (F = delta(t)) is

    u_delta(x, t) = H(t - x/cp) / (pi G x) * Im W(t/x + i0).        (3.1)

Branches on the upper lip:  g_a(p + i0) = -i sqrt(p^2 - s_a^2) for p > s_a,
= +sqrt(s_a^2 - p^2) for p < s_a.  For p > ss the product g_p g_s is real and
R is real and continuous across the cut; R has a simple zero at p = sR
(R > 0 on (ss, sR), R < 0 beyond), and (p + i0 - sR)^-1 = PV(p - sR)^-1
- i pi delta(p - sR).  Consequently, for p > ss:
    W_z is purely imaginary:  Im W_z = -ss^2 a_p / R(p)  (a_p = sqrt(p^2-sp^2))
        -> Cauchy principal value, NO delta:
        u_z impulse response ~ 1/(t - x/cR)  (a Hilbert-transformed Rayleigh
        pulse), u_z STEP response ~ ln|t - x/cR|  -> -infinity (upward spike),
    W_x is real: Im W_x = -pi N(sR)/R'(sR) delta(p - sR), N = p(ss^2-2p^2+2a_p a_s)
        -> u_x impulse response contains a delta(t - x/cR) (undistorted
        Rayleigh pulse), u_x STEP response JUMPS at x/cR (and is exactly
        constant, equal to the static Flamant value, afterwards).
For sp < p < ss (between P and S arrivals), with b_s = sqrt(ss^2 - p^2):
    Im W_z = -ss^2 a_p (ss^2 - 2p^2)^2 / |R|^2,
    Im W_x = 2 p ss^2 a_p b_s (ss^2 - 2p^2) / |R|^2,
    |R|^2 = (ss^2 - 2p^2)^4 + 16 p^4 a_p^2 b_s^2 .

Responses to other time functions follow by repeated time integration
(Cauchy formula; t - p x is the only time dependence):

  step  F = H(t):           u_H(x,t) = 1/(pi G) int_{sp}^{t/x} Im W(p) dp      (3.2)
  ramp  F = t H(t) [N/m/s]: u_1(x,t) = 1/(pi G) int_{sp}^{t/x} (t - p x) Im W(p) dp (3.3)

(the step response depends on t/x only: it is self-similar).  A load history
given as a piecewise-linear table (t_k, F_k) -- F = 0 before t_0, linear in
between, held at F_last after the last point -- is written EXACTLY as
F(t) = F_0 H(t - t_0) + sum_k c_k (t - t_k)_+ ,  c_k = slope change at t_k,
so  u(t) = F_0 u_H(t - t_0) + sum_k c_k u_1(t - t_k)   (no time stepping,
no discretisation of the convolution: exact up to the p-quadrature).

Strip load: uniform pressure p(t) on |x'| < b.  For a receiver at x > b the
distances xi = x - x' fill [xi1, xi2] = [x - b, x + b].  Integrating the line
kernels of (3.2)/(3.3) over xi analytically (order of integration swapped):

  int_{xi1}^{xi2} (t - p xi)_+^n / n! dxi
        = [ (t - p xi1)_+^{n+1} - (t - p xi2)_+^{n+1} ] / ((n+1)! p)      (3.4)

so the strip response is again ONE p-integral of Im W times the weight (3.4)
(piecewise smooth, breakpoints at p = t/xi2 and t/xi1).  For |x| < b the
strip is split at x' = x into two pieces with xi1 = 0 (then the weight decays
like 1/p and the integral extends to p = inf; handled by the substitution
u = 1/p).  Horizontal components of the two pieces enter with opposite signs.

===========================================================================
4. Numerical treatment of the singularities (exact up to quadrature)
===========================================================================
* Normalised slowness  q = p/ss;  k0 = cs/cp;  qR = cs/cR.
* sp < p < ss : p = sp + (ss - sp) sin^2(theta); removes both square-root
  end-point singularities; Gauss-Legendre in theta.
* p > ss      : p = ss cosh(w); removes the sqrt at ss and grades the ln-tail;
  Gauss-Legendre in w.
* Rayleigh pole (z component): rationalise,
     R R* = D(q^2),  R* = (2q^2-1)^2 + 4 q^2 a_p a_s  (> 0),
     D(Q) = 16(k0^2-1) Q^3 + (24-16k0^2) Q^2 - 8 Q + 1 = (Q - qR^2) Q2(Q),
  so Im W_z = phi(q)/(q - qR) with phi = -a_p R*/((q + qR) Q2(q^2)) smooth.
  On the window q in [1, 2 qR - 1] the term A w_c/(q - qR) (A = phi(qR),
  w_c = value at qR of the analytic continuation of the kernel piece that
  contains qR) is subtracted and its PV integral added analytically,
     PV int_1^{Q} dq/(q - qR) = ln| (Q - qR)/(1 - qR) | .
  Panels are split at 1, qR, 2qR-1 and at all kernel breakpoints.
* Rayleigh delta (x component): exact term -pi N(sR)/R'(sR) * weight(sR).
Default 40 Gauss points per panel; the self-test shows that 80 points change
the results by ~1e-13 relative (quadrature converged to round-off).

Near-Rayleigh behaviour of the STEP response (derived above, evaluated by the
code; numbers for K=7.3 GPa, G=2.8 GPa, rho=2842 kg/m^3 are printed by
--selftest):
     u_z,H(x,t) = (F A/(pi G)) ln|t - x/cR| + (continuous),  A > 0
     u_x,H jumps by  F Dx/(pi G)  (Dx < 0: toward the load) at t = x/cR.

===========================================================================
5. Late-time (static) limits used in the self-test
===========================================================================
For p -> inf, Im W_z -> (1 - nu)/p, so u_z,H ~ (1-nu) F/(pi G) ln(t/x) + C:
the 2-D static displacement is only defined up to a constant, but
   u_z,H(x1,t) - u_z,H(x2,t) -> (1-nu) F/(pi G) ln(x2/x1)
                             = 2 (1 - nu^2) F/(pi E) ln(x2/x1),
which is the Flamant (1892) result u_z = -(2(1-nu^2)F/(pi E)) ln|x| + C
(e.g. K.L. Johnson, Contact Mechanics, CUP 1985, Sec. 2.2), and
   u_x,H(x, t > x/cR) = -(1 - 2nu) F/(4G) sgn(x) = -(1-2nu)(1+nu) F/(2E) sgn(x)
exactly (Flamant horizontal surface displacement, toward the load).

===========================================================================
6. Sources
===========================================================================
* H. Lamb (1904), "On the propagation of tremors over the surface of an
  elastic solid", Phil. Trans. R. Soc. Lond. A 203, 1-42 (the problem; line
  source treated there).
* A.T. de Hoop (1960), "A modification of Cagniard's method for solving
  seismic pulse problems", Appl. Sci. Res. B 8, 349-356 (the inversion).
* J.D. Achenbach (1973), "Wave Propagation in Elastic Solids",
  North-Holland, Ch. 7 (forced motions of a half-space; normal line load by
  the Cagniard-de Hoop method) -- formulation and notation followed loosely.
* J. Miklowitz (1978), "The Theory of Elastic Waves and Waveguides", Ch. 4-5;
  E. Kausel (2006), "Fundamental Solutions in Elastodynamics", CUP (2-D Lamb
  problem) -- for orientation only.
* Flamant (1892), C. R. Acad. Sci. Paris 114, 1465; Johnson (1985) Sec. 2.2.
* Independent check (self-test (c)): complex-frequency ("exponential window")
  wavenumber integration, cf. Phinney (1965) JGR 70, 5107; Bouchon & Aki
  (1977) BSSA 67, 259.
The equations above (transform solution, branch choices, the PV/residue
split, the strip kernel (3.4), the rationalisation and subtraction) were
DERIVED BY THE AUTHOR OF THIS FILE and are verified numerically by the
self-test, not copied from a printed equation; equation numbers in the books
were not checked.

===========================================================================
7. Accuracy (measured by --selftest / --strict; numbers for the test medium
   K = 7.3 GPa, G = 2.8 GPa, rho = 2842 kg/m^3 -> cp = 1970.34 m/s (not
   1963), cs = 992.58 m/s, cR = 925.10 m/s, nu = 0.32996)
===========================================================================
* p-quadrature: 40 vs 80 Gauss points per panel differ by < 1e-12 of the peak
  (line and strip, u_z and u_x, both pulses, x = 0.5, 1, 2 m).
* Independent check: complex-frequency wavenumber integration of a directly
  solved (non-potential) plane-wave system, both results smoothed by the same
  Gaussian (sigma = 10 us): max difference 3.3e-6 of the peak over 24
  histories (line and strip b = 0.05 m; u_z, u_x; triangles of 1 ms and
  0.2 ms; x = 0.5, 1, 2 m; 0 <= t <= 4 ms).  With --strict (sigma = 3 us,
  x = 1 m, line load): 2e-6 of the peak.  The filter itself changes the
  unfiltered peaks by up to 7 % (10 us) / 1.5 % (3 us), so the comparison
  is made like-for-like; the unfiltered Cagniard result is what the public
  functions return.
* Flamant: late-time u_z(0.5 m) - u_z(2 m) of the step response differs from
  the static value by 1.0e-4 (t = 0.1 s) and 1.0e-6 (t = 1 s), i.e. it
  converges like (x/(cs t))^2 as predicted; u_x(t > x/cR) equals the static
  -(1-2nu)F/(4G) to 4e-14.
* Exact zero before x/cp; onset ~ (t - x/cp)^(3/2).
* Speed: one receiver, 2000 samples, triangular pulse: ~0.1 s (line),
  ~0.2 s (strip).
"""

import math
import sys
import time

import numpy as np
from scipy import optimize, special

__all__ = [
    "LambHalfSpace2D", "surface_green_step", "surface_green_ramp",
    "surface_response", "strip_surface_response", "triangle_pulse",
    "plot_example", "fk_reference", "selftest",
]

_GL = {}


def _gauss(m):
    if m not in _GL:
        _GL[m] = np.polynomial.legendre.leggauss(m)
    return _GL[m]


# ---------------------------------------------------------------------------
#  Core: Cagniard-de Hoop surface response
# ---------------------------------------------------------------------------
class LambHalfSpace2D:
    """Surface response of the plane-strain half-space to a vertical line or
    strip load (see module docstring for conventions and formulas)."""

    def __init__(self, rho, K, G, nquad=40):
        self.rho, self.K, self.G = float(rho), float(K), float(G)
        if not (self.rho > 0 and self.G > 0 and self.K + 4 * self.G / 3 > 0):
            raise ValueError("need rho > 0, G > 0, K + 4G/3 > 0")
        self.lam = self.K - 2.0 * self.G / 3.0
        self.cp = math.sqrt((self.K + 4.0 * self.G / 3.0) / self.rho)
        self.cs = math.sqrt(self.G / self.rho)
        self.nu = (3 * self.K - 2 * self.G) / (2 * (3 * self.K + self.G))
        self.E = 2 * self.G * (1 + self.nu)
        self.sp, self.ss = 1.0 / self.cp, 1.0 / self.cs
        self.nquad = int(nquad)
        k0 = self.cs / self.cp
        self.k0 = k0

        # Rayleigh root (normalised slowness q = p/ss > 1)
        def rfun(q):
            return (2 * q * q - 1) ** 2 - 4 * q * q * math.sqrt(q * q - k0 * k0) * math.sqrt(q * q - 1)
        qR = optimize.brentq(rfun, 1 + 1e-13, 2.0, xtol=1e-15, rtol=4 * np.finfo(float).eps)
        # rationalised cubic D(Q) = R R*,  Q = q^2
        Dc = np.array([16 * (k0 * k0 - 1), 24 - 16 * k0 * k0, -8.0, 1.0])
        dDc = np.polyder(Dc)
        QR = qR * qR
        for _ in range(4):                                   # Newton polish
            QR -= np.polyval(Dc, QR) / np.polyval(dDc, QR)
        qR = math.sqrt(QR)
        Q2, rem = np.polydiv(Dc, np.array([1.0, -QR]))
        self._Q2 = Q2
        # Q2 must not vanish for q >= 1 (spurious roots of the rationalised eq.)
        for r in np.roots(Q2):
            if abs(r.imag) < 1e-12 and r.real >= 1.0:
                raise RuntimeError("spurious Rayleigh root on the Cagniard path")
        self.qR = qR
        self.sR = qR * self.ss
        self.cR = 1.0 / self.sR
        self.qw = 2 * qR - 1                                  # subtraction window end
        apR, asR = math.sqrt(QR - k0 * k0), math.sqrt(QR - 1)
        RstarR = (2 * QR - 1) ** 2 + 4 * QR * apR * asR
        dR = 2 * qR * np.polyval(dDc, QR) / RstarR            # R'(qR) (normalised)
        self.dR = dR
        self.A = -apR / dR                                    # Im W_z ~ A/(q-qR)
        self.A_check = self._phi(np.array(qR))                # same number, other formula
        NR = qR * (1 - 2 * QR + 2 * apR * asR)
        self.Dx = -math.pi * NR / dR                          # Im W_x = Dx delta(q-qR)

    # ---- integrand pieces (normalised slowness) ---------------------------
    def _phi(self, q):
        """phi(q) = (q - qR) Im W_z(q + i0) for q > 1 (smooth through qR)."""
        k0 = self.k0
        ap = np.sqrt(q * q - k0 * k0)
        as_ = np.sqrt(np.maximum(q * q - 1.0, 0.0))
        rstar = (2 * q * q - 1) ** 2 + 4 * q * q * ap * as_
        return -ap * rstar / ((q + self.qR) * np.polyval(self._Q2, q * q))

    def imW_region1(self, q):
        """(Im W_z, Im W_x) on k0 < q < 1 (normalised; W/ss in physical units)."""
        k0 = self.k0
        ap = np.sqrt(np.maximum(q * q - k0 * k0, 0.0))
        bs = np.sqrt(np.maximum(1.0 - q * q, 0.0))
        c = 1 - 2 * q * q
        R2 = c ** 4 + 16 * q ** 4 * ap * ap * bs * bs
        return -ap * c * c / R2, 2 * q * ap * bs * c / R2

    # ---- kernels ----------------------------------------------------------
    @staticmethod
    def _kern(p, tt, xi1, xi2, n, line, tau1):
        """time/space weight multiplying Im W(p) dp (physical slowness p)."""
        if line:
            return (tt - p * xi1) ** n / math.factorial(n)
        aB = tt - p * xi1
        if n == 0:
            fB = aB / p
            fA = np.full_like(fB, xi2 - xi1)
        else:
            fB = aB * aB / (2 * p)
            fA = (xi2 - xi1) * (2 * tt - p * (xi1 + xi2)) / 2.0   # factored difference
        return np.where(p < tau1, fA, fB)

    # ---- the p-integral ---------------------------------------------------
    def integral(self, t, xi1, xi2, n, nquad=None):
        """(I_z, I_x) = 1/(pi G) [int Im W(p) kern_n(p; t) dp + pole terms]
        for a unit line load (xi1 == xi2 == x > 0) or a unit-pressure strip
        occupying distances [xi1, xi2] (0 <= xi1 < xi2) from the receiver.
        n = 0: Heaviside load, n = 1: unit ramp load (t H(t)).  t: array."""
        t = np.atleast_1d(np.asarray(t, dtype=float))
        Iz = np.zeros_like(t)
        Ix = np.zeros_like(t)
        line = (xi1 == xi2)
        ss, k0, qR, qw = self.ss, self.k0, self.qR, self.qw
        valid = t > xi1 * self.sp if xi1 > 0 else t > 0
        if not np.any(valid):
            return Iz, Ix
        tt = t[valid]
        N = tt.size
        m = self.nquad if nquad is None else int(nquad)
        xg, wg = _gauss(m)
        # normalised breakpoints
        tail = False
        if line:
            tau1 = tt / (xi1 * ss)
            bps = [tau1]
            Pend = tau1
        else:
            tau1 = tt / (xi2 * ss)
            if xi1 > 0:
                Pend = tt / (xi1 * ss)
            else:
                tail = True
                Pend = np.maximum(qw, tau1) * 1.5
            bps = [tau1, Pend]
        T1 = tau1 * ss                      # physical slowness of kernel kink (strip)
        tcol = tt[:, None]
        Tcol = T1[:, None]

        def K(qn):
            return self._kern(ss * qn, tcol, xi1, xi2, n, line, Tcol)

        # -- region 1: k0 < q < 1, theta substitution -----------------------
        L = 1.0 - k0
        top1 = np.minimum(1.0, Pend)
        e1 = np.sort(np.stack([np.clip(b, k0, top1) for b in
                               [np.full(N, k0), np.full(N, 1.0)] + list(bps)]), axis=0)
        th = np.arcsin(np.sqrt(np.clip((e1 - k0) / L, 0.0, 1.0)))
        accz = np.zeros(N)
        accx = np.zeros(N)
        for j in range(e1.shape[0] - 1):
            ha = 0.5 * (th[j + 1] - th[j])
            if not np.any(ha > 0):
                continue
            thn = (0.5 * (th[j + 1] + th[j]))[:, None] + ha[:, None] * xg[None, :]
            sn, cn = np.sin(thn), np.cos(thn)
            qn = k0 + L * sn * sn
            ap = sn * np.sqrt(L * (qn + k0))
            bs = cn * np.sqrt(L * (1.0 + qn))
            c = 1 - 2 * qn * qn
            R2 = c ** 4 + 16 * qn ** 4 * (ap * bs) ** 2
            jac = 2 * L * sn * cn * ha[:, None] * wg[None, :]
            kv = K(qn) * jac
            accz += np.sum((-ap * c * c / R2) * kv, axis=1)
            accx += np.sum((2 * qn * ap * bs * c / R2) * kv, axis=1)

        # -- pole data ---------------------------------------------------------
        kc = self._kern(np.array(ss * qR), tt, xi1, xi2, n, line, T1)   # analytic continuation
        if line:
            kact = np.where(tt > ss * qR * xi1, kc, 0.0)
        else:
            kact = np.where(tail | (qR < Pend), kc, 0.0)
        accx += self.Dx * kact

        # -- region 2: q > 1, cosh substitution, PV subtraction on window ------
        has2 = Pend > 1.0
        if np.any(has2):
            top2 = np.maximum(1.0, Pend)
            e2 = np.sort(np.stack([np.clip(b, 1.0, top2) for b in
                                   [np.full(N, 1.0), np.full(N, qR), np.full(N, qw)] + list(bps)]),
                         axis=0)
            w = np.arccosh(e2)
            # pole strength times the value at qR of the analytic continuation
            # of each kernel piece (piece A: p < t/xi2, piece B: beyond)
            pq = np.array(ss * qR)
            if line:
                cA = cB = self.A * kc
            else:
                cA = self.A * self._kern(pq, tt, xi1, xi2, n, False, np.inf)
                cB = self.A * self._kern(pq, tt, xi1, xi2, n, False, -np.inf)
            lnsum = np.zeros(N)
            for j in range(e2.shape[0] - 1):
                ha = 0.5 * (w[j + 1] - w[j])
                if not np.any(ha > 0):
                    continue
                a_, b_ = e2[j], e2[j + 1]
                mid = 0.5 * (a_ + b_)
                # subtract c_j/(q - qR) on panels inside the window [1, 2qR-1]
                cj = np.where(mid < qw, np.where(mid < tau1, cA, cB), 0.0)
                wm = 0.5 * (w[j + 1] + w[j])
                wn = wm[:, None] + ha[:, None] * xg[None, :]
                qn = np.cosh(wn)
                jac = np.sinh(wn) * ha[:, None] * wg[None, :]
                with np.errstate(divide="ignore", invalid="ignore"):
                    f = (self._phi(qn) * K(qn) - cj[:, None]) / (qn - qR)
                    f = np.where(jac != 0.0, f * jac, 0.0)   # zero-length panels
                accz += np.sum(f, axis=1)
                # analytic PV part: c_j ln|(b - qR)/(a - qR)|; a log at an edge
                # equal to qR cancels between the two adjacent panels (kernel
                # continuous there), so it is dropped on both sides.
                with np.errstate(divide="ignore"):
                    la = np.where(a_ == qR, 0.0, np.log(np.abs(a_ - qR)))
                    lb = np.where(b_ == qR, 0.0, np.log(np.abs(b_ - qR)))
                lnsum += np.where(cj != 0.0, cj * (lb - la), 0.0)
            accz += lnsum
            if line and n == 0:
                # step load observed exactly at t = x/cR: logarithmic infinity
                accz[tau1 == qR] = -math.copysign(np.inf, self.A)
        if tail:
            # p from Pend to infinity, u = 1/q (normalised), kernel piece B = t^(n+1)/((n+1)! p)
            ua = 1.0 / Pend
            un = 0.5 * ua[:, None] * (xg[None, :] + 1.0)
            qn = 1.0 / un
            kB = tcol ** (n + 1) / (math.factorial(n + 1) * ss * qn)
            f = self._phi(qn) / (qn - qR) * kB / (un * un)
            accz += np.sum(f * (0.5 * ua[:, None] * wg[None, :]), axis=1)

        Iz[valid] = accz / (math.pi * self.G)
        Ix[valid] = accx / (math.pi * self.G)
        return Iz, Ix

    # ---- load histories -----------------------------------------------------
    def _history(self, times, table, parts, nquad=None):
        """parts: list of (xi1, xi2, sign_x, scale).  table: (t_k, F_k)."""
        times = np.atleast_1d(np.asarray(times, dtype=float))
        tk, Fk = _as_table(table)
        uz = np.zeros_like(times)
        ux = np.zeros_like(times)
        slopes = np.diff(Fk) / np.diff(tk) if tk.size > 1 else np.zeros(0)
        ck = np.diff(np.concatenate([[0.0], slopes, [0.0]]))
        tscale = max(np.max(np.abs(times)), np.max(np.abs(tk)), 1e-30)
        for (xi1, xi2, sgn, scale) in parts:
            f_init = Fk[0]
            if f_init != 0.0:
                z, x_ = self.integral(times - tk[0], xi1, xi2, 0, nquad)
                uz += scale * f_init * z
                ux += scale * sgn * f_init * x_
            use = np.abs(ck) > 0
            if not np.any(use):
                continue
            args = times[:, None] - tk[None, use]
            keys = np.round(args / tscale * 1e12)
            uk, inv = np.unique(keys, return_inverse=True)
            vals = uk * tscale * 1e-12
            z = np.zeros_like(vals)
            x_ = np.zeros_like(vals)
            chunk = 20000
            for i0 in range(0, vals.size, chunk):
                z[i0:i0 + chunk], x_[i0:i0 + chunk] = self.integral(vals[i0:i0 + chunk], xi1, xi2, 1, nquad)
            inv = inv.reshape(args.shape)
            uz += scale * (z[inv] @ ck[use])
            ux += scale * sgn * (x_[inv] @ ck[use])
        return uz, ux

    def line_response(self, x, times, force_history, nquad=None):
        x = float(x)
        if x == 0:
            raise ValueError("receiver at the line load (x = 0) is singular")
        uz, ux = self._history(times, force_history, [(abs(x), abs(x), 1.0, 1.0)], nquad)
        return uz, math.copysign(1.0, x) * ux

    def strip_response(self, x, b, times, pressure_history, nquad=None):
        x, b = float(x), float(b)
        if b <= 0:
            raise ValueError("b must be > 0")
        ax, sg = abs(x), (1.0 if x >= 0 else -1.0)
        if ax > b:
            parts = [(ax - b, ax + b, 1.0, 1.0)]
        else:
            parts = [(0.0, ax + b, 1.0, 1.0)]
            if b - ax > 0:
                parts.append((0.0, b - ax, -1.0, 1.0))
        uz, ux = self._history(times, pressure_history, parts, nquad)
        return uz, sg * ux


def _as_table(table):
    if isinstance(table, (tuple, list)) and len(table) == 2 and np.ndim(table[0]) == 1:
        tk, Fk = np.asarray(table[0], float), np.asarray(table[1], float)
    else:
        arr = np.asarray(table, float)
        tk, Fk = arr[:, 0], arr[:, 1]
    if tk.size < 1 or tk.size != Fk.size or np.any(np.diff(tk) <= 0):
        raise ValueError("load table needs strictly increasing times")
    return tk, Fk


_MEDIA = {}


def _medium(rho, K, G, nquad=40):
    key = (float(rho), float(K), float(G), int(nquad))
    if key not in _MEDIA:
        _MEDIA[key] = LambHalfSpace2D(rho, K, G, nquad)
    return _MEDIA[key]


# ---------------------------------------------------------------------------
#  Public functions
# ---------------------------------------------------------------------------
def surface_green_step(x, t, rho, K, G):
    """Surface displacement (u_z [down +], u_x [+x]) at distance x != 0 due to a
    unit line load F(t) = 1 N/m * H(t) at x = 0.  Returns two arrays (m).
    u_z has a logarithmic singularity at t = |x|/cR, u_x a jump there."""
    med = _medium(rho, K, G)
    x = float(x)
    z, xx = med.integral(t, abs(x), abs(x), 0)
    return z, math.copysign(1.0, x) * xx


def surface_green_ramp(x, t, rho, K, G):
    """Same for F(t) = 1 N/m/s * t H(t) (continuous; kink ~ (t-tR) ln|t-tR|)."""
    med = _medium(rho, K, G)
    x = float(x)
    z, xx = med.integral(t, abs(x), abs(x), 1)
    return z, math.copysign(1.0, x) * xx


def surface_response(x, times, force_history, rho, K, G, nquad=40):
    """(u_z, u_x) [m] at horizontal distance x [m] for a line load F(t) [N/m].
    force_history: (t_k, F_k) or an (N, 2) array; F = 0 before t_0, linear
    between points, held at F_last after the last point (so end a pulse with 0).
    Exact piecewise-linear convolution (see docstring)."""
    return _medium(rho, K, G, nquad).line_response(x, times, force_history)


def strip_surface_response(x, b, times, pressure_history, rho, K, G, nquad=40):
    """(u_z, u_x) [m] at x for a uniform pressure p(t) [Pa] over |x'| < b
    (total force 2 b p per unit length).  Works inside and outside the strip."""
    return _medium(rho, K, G, nquad).strip_response(x, b, times, pressure_history)


def triangle_pulse(td, F0=1.0, tpeak=None, t0=0.0):
    """Piecewise-linear table of a triangular pulse of duration td."""
    tpeak = 0.5 * td if tpeak is None else tpeak
    return (np.array([t0, t0 + tpeak, t0 + td]), np.array([0.0, F0, 0.0]))


# ---------------------------------------------------------------------------
#  Independent reference: complex-frequency wavenumber integration
# ---------------------------------------------------------------------------
def _direct_surface_solve(k, s, lam, G, sp, ss):
    """u~_z, u~_x at z = 0 per unit load (sigma_zz = -1 delta(x)) for fields
    ~ exp(-i k x + s t): P wave (-ik, -nu_p) e^{-nu_p z}, S wave (nu_s, -ik) e^{-nu_s z};
    traction 2x2 system solved numerically (independent of the potential algebra)."""
    nup = np.sqrt(k * k + (s * sp) ** 2)
    nus = np.sqrt(k * k + (s * ss) ** 2)
    ik = 1j * k
    # displacement vectors and d/dx -> -ik, d/dz -> -nu
    modes = []
    for (Ux, Uz, nuv) in ((-ik, -nup, nup), (nus, -ik, nus)):
        dxux, dzuz = -ik * Ux, -nuv * Uz
        dzux, dxuz = -nuv * Ux, -ik * Uz
        szz = lam * (dxux + dzuz) + 2 * G * dzuz
        sxz = G * (dzux + dxuz)
        modes.append((Ux, Uz, szz, sxz))
    (UxP, UzP, a11, a21), (UxS, UzS, a12, a22) = modes
    det = a11 * a22 - a12 * a21
    aP = (-1.0 * a22) / det
    aS = (a21 * 1.0) / det
    return UzP * aP + UzS * aS, UxP * aP + UxS * aS


def fk_reference(xs, t_out, tables, rho, K, G, sigma=10e-6, T=16e-3, epsT=10.0,
                 strip_b=None, kfac=10.0, kabs=600.0, nfilt=25.0):
    """Independent solution by numerical Fourier-Laplace inversion:
    u(x,t) = e^{eps t}/pi Re int_0^inf u^(x, eps+i w) e^{i w t} dw,
    u^(x,s) = 1/(2pi) int u~(k,s) e^{-ikx} dk (Gauss-Legendre panels in k,
    asymptotic 1/k tail subtracted analytically), with the Cagniard-free
    transform solution of _direct_surface_solve, a Gaussian time filter of
    std sigma (exp(s^2 sigma^2/2)), period T, damping eps = epsT/T.
    Returns dict with 'line' (and 'strip') -> (uz, ux) arrays of shape
    (len(tables), len(xs), len(t_out))."""
    lam = K - 2 * G / 3
    cp, cs = math.sqrt((K + 4 * G / 3) / rho), math.sqrt(G / rho)
    sp, ss = 1 / cp, 1 / cs
    sR = _medium(rho, K, G).sR        # used ONLY to place refined k-panels
    eps = epsT / T
    dw = 2 * math.pi / T
    wmax = math.sqrt(2 * nfilt) / sigma
    ws = np.arange(0.0, wmax + dw, dw)
    xs = np.atleast_1d(np.asarray(xs, float))
    t_out = np.atleast_1d(np.asarray(t_out, float))
    xg, wg = _gauss(8)
    h = math.pi / xs.max()
    grade = 2.0 ** np.arange(-4, 9)
    nstrip = 1 if strip_b is None else 2
    Uz = np.zeros((nstrip, ws.size, xs.size), complex)
    Ux = np.zeros_like(Uz)
    for j, w in enumerate(ws):
        s = eps + 1j * w
        sa = abs(s)
        kmax = max(kfac * sa * ss, kabs)
        E = [np.arange(0.0, kmax, h), [kmax]]
        for sl in (sp, ss, sR):
            kc, d = w * sl, eps * sl
            E.append(kc + d * grade)
            E.append(kc - d * grade)
            E.append([kc])
        edges = np.unique(np.clip(np.concatenate(E), 0.0, kmax))
        a, b = edges[:-1], edges[1:]
        kk = (0.5 * (a + b))[:, None] + (0.5 * (b - a))[:, None] * xg[None, :]
        wk = (0.5 * (b - a))[:, None] * wg[None, :]
        kk, wk = kk.ravel(), wk.ravel()
        uz, ux = _direct_surface_solve(kk, s, lam, G, sp, ss)
        # asymptotic coefficients  u~ ~ c/k, by Richardson from two large k
        k1 = 1e3 * max(sa * ss, 1.0)
        z1, x1 = _direct_surface_solve(np.array([k1, 2 * k1]), s, lam, G, sp, ss)
        cz = (4 * 2 * k1 * z1[1] - k1 * z1[0]) / 3
        cx = (4 * 2 * k1 * x1[1] - k1 * x1[0]) / 3
        asub = max(sa * ss, 1.0 / xs.max())
        rz = uz - cz / np.sqrt(kk * kk + asub * asub)
        rx = ux - cx * kk / (kk * kk + asub * asub)
        ckx = np.cos(kk[:, None] * xs[None, :])
        skx = np.sin(kk[:, None] * xs[None, :])
        # tail corrections at kmax (first term of integration by parts)
        uzm, uxm = _direct_surface_solve(np.array([kmax]), s, lam, G, sp, ss)
        rzm = uzm[0] - cz / math.sqrt(kmax ** 2 + asub ** 2)
        rxm = uxm[0] - cx * kmax / (kmax ** 2 + asub ** 2)
        Iz = (rz * wk) @ ckx + cz * special.k0(asub * xs) - rzm * np.sin(kmax * xs) / xs
        Ix = (rx * wk) @ skx + cx * 0.5 * math.pi * np.exp(-asub * xs) + rxm * np.cos(kmax * xs) / xs
        Uz[0, j] = Iz / math.pi
        Ux[0, j] = -1j * Ix / math.pi
        if strip_b is not None:
            # strip of unit pressure: transform 2 sin(kb)/k; the subtracted
            # asymptotic parts are integrated over the strip in x-space
            # (requires x > b): int K0(a|xi|) dxi and (pi/2) int e^{-a xi} dxi
            sb = 2 * np.sin(kk * strip_b) / kk
            gq, gw = _gauss(24)
            xis = xs[:, None] + strip_b * gq[None, :]
            k0int = (special.k0(asub * xis) * gw[None, :]).sum(axis=1) * strip_b
            e_int = 0.5 * math.pi * np.exp(-asub * xs) * 2 * np.sinh(asub * strip_b) / asub
            Uz[1, j] = ((rz * sb * wk) @ ckx + cz * k0int) / math.pi
            Ux[1, j] = -1j * ((rx * sb * wk) @ skx + cx * e_int) / math.pi
    # loads: Laplace transform of the piecewise-linear history, Gaussian filter
    svec = eps + 1j * ws
    filt = np.exp(0.5 * (svec * sigma) ** 2)
    wtrap = np.full(ws.size, dw)
    wtrap[0] *= 0.5
    ph = np.exp(1j * np.outer(ws, t_out))                  # (Nw, Nt)
    amp = np.exp(eps * t_out) / math.pi
    out = {}
    res_z = np.zeros((nstrip, len(tables), xs.size, t_out.size))
    res_x = np.zeros_like(res_z)
    for it, tab in enumerate(tables):
        tk, Fk = _as_table(tab)
        slopes = np.diff(Fk) / np.diff(tk) if tk.size > 1 else np.zeros(0)
        ck = np.diff(np.concatenate([[0.0], slopes, [0.0]]))
        Fh = Fk[0] * np.exp(-svec * tk[0]) / svec
        for c, tkk in zip(ck, tk):
            Fh = Fh + c * np.exp(-svec * tkk) / svec ** 2
        spec = Fh * filt * wtrap
        for ist in range(nstrip):
            res_z[ist, it] = amp * np.real((Uz[ist] * spec[:, None]).T @ ph)
            res_x[ist, it] = amp * np.real((Ux[ist] * spec[:, None]).T @ ph)
    out["line"] = (res_z[0], res_x[0])
    if strip_b is not None:
        out["strip"] = (res_z[1], res_x[1])
    return out


def _gauss_smooth(u, dt, sigma):
    """Convolve uniformly sampled u (zero before the first sample) with a
    normalised Gaussian of std sigma (trapezoid/discrete)."""
    nh = int(math.ceil(8 * sigma / dt))
    tau = np.arange(-nh, nh + 1) * dt
    g = np.exp(-0.5 * (tau / sigma) ** 2)
    g /= g.sum()
    return np.convolve(u, g, mode="full")[nh:nh + u.size]


# ---------------------------------------------------------------------------
#  Self-test
# ---------------------------------------------------------------------------
RHO, KB, GS = 2842.0, 7.3e9, 2.8e9
XREC = (0.5, 1.0, 2.0)
F0 = 1e6
BSTRIP = 0.05


def selftest(verbose=True, sigma=10e-6):
    med = _medium(RHO, KB, GS)
    rows = []

    def check(name, value, tol, info=""):
        ok = bool(np.isfinite(value) and value <= tol)
        rows.append((name, value, tol, ok, info))
        return ok

    nu, G = med.nu, med.G
    if verbose:
        print("Medium: rho=%g K=%g G=%g  ->  cp=%.3f cs=%.3f cR=%.3f m/s, nu=%.5f"
              % (RHO, KB, GS, med.cp, med.cs, med.cR, nu))
        print("Rayleigh-pole data (normalised): qR=cs/cR=%.12f  A=%.6e (check %.6e)  Dx=%.6e"
              % (med.qR, med.A, float(med.A_check), med.Dx))
        print("  step response near x/cR:  u_z ~ (F*%.5f/(pi G)) ln|t-x/cR|;"
              "  u_x jump = F*%.6f/(pi G) = %.4e m per N/m" % (med.A, med.Dx, med.Dx / (math.pi * G)))

    # consistency of the two pole-strength formulas and Rayleigh speed vs Viktorov
    check("pole strength: two formulas agree (rel)", abs(med.A / float(med.A_check) - 1), 1e-12)
    vik = (0.862 + 1.14 * nu) / (1 + nu)
    check("cR/cs vs Viktorov approx (rel, approx!)", abs(med.cR / med.cs / vik - 1), 5e-3,
          "cR/cs=%.6f, approx %.6f" % (med.cR / med.cs, vik))
    # transform-domain formula of the docstring vs independent direct 2x2 solve
    errs = []
    for s in (300.0, 2000.0 + 5000j, 50.0 + 1e5j):
        k = np.array([0.3, 3.0, 30.0, 300.0]) * abs(s) * med.ss / 10
        uzd, uxd = _direct_surface_solve(k, s, med.lam, G, med.sp, med.ss)
        nup, nus = np.sqrt(k * k + (s * med.sp) ** 2), np.sqrt(k * k + (s * med.ss) ** 2)
        den = (s * s * med.ss ** 2 + 2 * k * k) ** 2 - 4 * k * k * nup * nus
        uzc = s * s * med.ss ** 2 * nup / (G * den)
        uxc = 1j * k * (s * s * med.ss ** 2 + 2 * k * k - 2 * nup * nus) / (G * den)
        errs += list(np.abs(uzd / uzc - 1)) + list(np.abs(uxd / uxc - 1))
    check("transform solution vs direct 2x2 solve (rel)", max(errs), 1e-9)

    # (a) arrivals
    x = 1.0
    tp = x / med.cp
    tt = np.array([0.5 * tp, 0.999999 * tp, tp])
    z, xx = surface_green_step(x, tt, RHO, KB, GS)
    check("(a) step resp. exactly 0 for t <= x/cp", float(np.max(np.abs(np.r_[z, xx]))), 0.0)
    dtp = np.array([1e-9, 1e-8]) * tp
    z, _ = surface_green_step(x, tp + dtp, RHO, KB, GS)
    expo = math.log(z[1] / z[0]) / math.log(10.0)
    check("(a) onset u_z ~ (t-tp)^1.5 (exponent err)", abs(expo - 1.5), 1e-3, "exponent %.6f" % expo)

    # Rayleigh singularity: u_z - (A/piG) ln|t - tR| continuous across tR; u_x jump
    tR = x / med.cR
    d = np.array([-1e-7, -1e-8, 1e-8, 1e-7]) * tR
    z, xx = surface_green_step(x, tR + d, RHO, KB, GS)
    reg = z - med.A / (math.pi * G) * np.log(np.abs(d / x / med.ss))
    check("Rayleigh: u_z - A/(piG) ln|t-tR| continuous (rel)", abs(reg[2] - reg[1]) / abs(reg[1]), 1e-5,
          "regular part %.6e / %.6e" % (reg[1], reg[2]))
    jump = xx[2] - xx[1]
    check("Rayleigh: u_x jump = Dx/(pi G) (rel)", abs(jump / (med.Dx / (math.pi * G)) - 1), 1e-5)

    # (b) Flamant
    x1, x2 = 0.5, 2.0
    flam = (1 - nu) / (math.pi * G) * math.log(x2 / x1)
    flamE = 2 * (1 - nu ** 2) / (math.pi * med.E) * math.log(x2 / x1)
    # the dynamic difference approaches Flamant like (x/(cs t))^2 (next term of
    # Im W_z ~ (1-nu)/p + O(p^-3)); check the value and the convergence order
    ferr = []
    for tl in (0.1, 1.0):
        z1, _ = surface_green_step(x1, [tl], RHO, KB, GS)
        z2, _ = surface_green_step(x2, [tl], RHO, KB, GS)
        ferr.append(abs((z1[0] - z2[0]) / flam - 1))
        check("(b) Flamant u_z(0.5m)-u_z(2m), step, t=%gs (rel)" % tl, ferr[-1],
              3e-4 if tl < 0.5 else 3e-6,
              "Flamant (1-nu)F ln4/(piG)=%.6e = 2(1-nu^2)F ln4/(piE)=%.6e m per N/m" % (flam, flamE))
    check("(b) ... convergence order in t (expect 2)", abs(math.log10(ferr[0] / ferr[1]) - 2), 0.05,
          "order %.4f" % math.log10(ferr[0] / ferr[1]))
    sx = -(1 - 2 * nu) / (4 * G)
    _, xx = surface_green_step(1.0, [1.01 / med.cR, 3e-3, 1.0], RHO, KB, GS)
    check("(b) u_x step, t > x/cR == -(1-2nu)F/(4G) (rel)", float(np.max(np.abs(xx / sx - 1))), 1e-10)

    # quadrature convergence
    times = np.linspace(0, 4e-3, 801)
    hi = LambHalfSpace2D(RHO, KB, GS, nquad=80)
    worst = 0.0
    for td in (1e-3, 0.2e-3):
        tab = triangle_pulse(td, F0)
        for x in XREC:
            a = med.line_response(x, times, tab)
            bq = hi.line_response(x, times, tab)
            for u1, u2 in zip(a, bq):
                worst = max(worst, np.max(np.abs(u1 - u2)) / np.max(np.abs(u2)))
            a = med.strip_response(x, BSTRIP, times, (tab[0], tab[1] / (2 * BSTRIP)))
            bq = hi.strip_response(x, BSTRIP, times, (tab[0], tab[1] / (2 * BSTRIP)))
            for u1, u2 in zip(a, bq):
                worst = max(worst, np.max(np.abs(u1 - u2)) / np.max(np.abs(u2)))
    check("quadrature 40 vs 80 pts (max rel. to peak)", worst, 1e-10)

    # (c) independent complex-frequency wavenumber integration
    t_fk = np.arange(0, 4.0e-3 + 1e-12, 10e-6)
    tabs = [triangle_pulse(1e-3, F0), triangle_pulse(0.2e-3, F0)]
    t0 = time.time()
    fk = fk_reference(XREC, t_fk, tabs, RHO, KB, GS, sigma=sigma, strip_b=BSTRIP)
    t_fkref = time.time() - t0
    # the Cagniard result is smoothed by a discrete convolution on a fine
    # uniform grid (sigma/40 resolves the log-kinks of the line-load response
    # to ~1e-6; the smoother strip response needs only sigma/10)
    grids = {}
    for kind, div in (("line", 40), ("strip", 10)):
        dtf = sigma / div
        tf = np.arange(0, 4.0e-3 + 10 * sigma, dtf)
        grids[kind] = (dtf, tf, np.rint(t_fk / dtf).astype(int))
    c_rows = []
    for it, tab in enumerate(tabs):
        ptab = (tab[0], tab[1] / (2 * BSTRIP))
        for ix, x in enumerate(XREC):
            for kind, (fz, fx) in (("line", fk["line"]), ("strip", fk["strip"])):
                dtf, tf, idx = grids[kind]
                if kind == "line":
                    uz, ux = med.line_response(x, tf, tab)
                else:   # FK strip result is per unit pressure = table value
                    uz, ux = med.strip_response(x, BSTRIP, tf, ptab)
                    fz, fx = fz / (2 * BSTRIP), fx / (2 * BSTRIP)
                for comp, u, ufk in (("uz", uz, fz[it, ix]), ("ux", ux, fx[it, ix])):
                    us = _gauss_smooth(u, dtf, sigma)[idx]
                    pk = np.max(np.abs(us))
                    err = np.max(np.abs(us - ufk)) / pk
                    # pre-arrival: independent solution ~ 0 before x/cp (minus filter width)
                    pre = t_fk < (x - (BSTRIP if kind == "strip" else 0)) / med.cp - 6 * sigma
                    prerr = np.max(np.abs(ufk[pre])) / pk if np.any(pre) else 0.0
                    filt = np.max(np.abs(us - u[idx])) / np.max(np.abs(u[idx]))
                    c_rows.append((tab[0][-1], x, kind, comp, err, prerr, filt, np.max(np.abs(u))))
    cmax = max(r[4] for r in c_rows)
    amax = max(r[5] for r in c_rows)
    check("(c) Cagniard vs FK, all 24 histories (max rel. to peak)", cmax, 1e-3,
          "FK time %.1fs, sigma=%gus" % (t_fkref, sigma * 1e6))
    check("(a) FK solution before x/cp - 6 sigma (rel. to peak)", amax, 1e-3)

    # (d) linearity and scaling
    tab = triangle_pulse(1e-3, F0)
    t = np.linspace(0, 4e-3, 401)
    uz, ux = surface_response(1.0, t, tab, RHO, KB, GS)
    uz3, ux3 = surface_response(1.0, t, (tab[0], 3 * tab[1]), RHO, KB, GS)
    check("(d) linear in F (rel)", max(np.max(np.abs(uz3 - 3 * uz)), np.max(np.abs(ux3 - 3 * ux))) / np.max(np.abs(uz)), 1e-12)
    al = 3.7
    uza, uxa = surface_response(1.0, t, tab, al * RHO, al * KB, al * GS)
    check("(d) (rho,K,G)*a -> u/a (rel)", np.max(np.abs(uza * al - uz)) / np.max(np.abs(uz)), 1e-12)
    lam_ = 2.0
    uzl, uxl = surface_response(lam_ * 1.0, lam_ * t, (lam_ * tab[0], tab[1]), RHO, KB, GS)
    check("(d) u(lx, lt; l*td) = u(x,t;td) (rel)", np.max(np.abs(uzl - uz)) / np.max(np.abs(uz)), 1e-10)
    # (difference is physical smoothing, O(b) near the Rayleigh kinks)
    bb = 1e-6
    sz, sx_ = strip_surface_response(1.0, bb, t, (tab[0], tab[1] / (2 * bb)), RHO, KB, GS)
    check("(d) strip b=1um == line with F=2bp (rel)", max(np.max(np.abs(sz - uz)) / np.max(np.abs(uz)),
          np.max(np.abs(sx_ - ux)) / np.max(np.abs(ux))), 1e-7)
    # strip vs brute-force superposition of line loads (Gauss-Legendre over x')
    ptab = (tab[0], tab[1] / (2 * BSTRIP))
    for xr in (1.0, 0.02):
        sz, sx_ = strip_surface_response(xr, BSTRIP, t, ptab, RHO, KB, GS)
        ng = 400
        xgq, wgq = _gauss(ng)
        if xr > BSTRIP:
            segs = [(-BSTRIP, BSTRIP)]
        else:
            segs = [(-BSTRIP, xr), (xr, BSTRIP)]
        bz = np.zeros_like(t)
        bx = np.zeros_like(t)
        for (lo, hi_) in segs:
            for xp, wq in zip(0.5 * (lo + hi_) + 0.5 * (hi_ - lo) * xgq, 0.5 * (hi_ - lo) * wgq):
                z, xx = surface_response(xr - xp, t, ptab, RHO, KB, GS)
                bz += wq * z
                bx += wq * xx
        e = max(np.max(np.abs(sz - bz)) / np.max(np.abs(sz)), np.max(np.abs(sx_ - bx)) / np.max(np.abs(sx_)))
        check("(d) strip kernel vs 400-pt superposition, x=%g (rel)" % xr, e, 2e-3 if xr < BSTRIP else 1e-4)

    # speed: one receiver, 2000 samples
    t2k = np.linspace(0, 5e-3, 2000)
    t0 = time.time()
    surface_response(2.0, t2k, triangle_pulse(0.2e-3, F0), RHO, KB, GS)
    t_line = time.time() - t0
    t0 = time.time()
    strip_surface_response(2.0, BSTRIP, t2k, (tab[0], tab[1] / (2 * BSTRIP)), RHO, KB, GS)
    t_strip = time.time() - t0
    check("speed: 2000 samples, line load [s]", t_line, 10.0)
    check("speed: 2000 samples, strip load [s]", t_strip, 10.0)

    if verbose:
        print("\nFK comparison (both filtered by the same Gaussian, sigma=%g us):" % (sigma * 1e6))
        print("   td[ms]  x[m]  load   comp   peak|u|[m]   err/peak   preArrival/peak  filterEffect/peak")
        for r in c_rows:
            print("   %5.2f  %4.1f  %-5s  %-4s  %11.4e   %9.2e   %9.2e        %9.2e" %
                  (r[0] * 1e3, r[1], r[2], r[3], r[7], r[4], r[5], r[6]))
        print("\n%-60s %11s %9s %s" % ("check", "value", "tol", "result"))
        for name, val, tol, ok, info in rows:
            print("%-60s %11.3e %9.1e %s %s" % (name, val, tol, "PASS" if ok else "FAIL", info))
    return all(r[3] for r in rows), rows


def strict_fk_check(sigma=3e-6, x=1.0, verbose=True):
    """Optional, slower (~1 min) version of self-test (c): Gaussian filter of
    only 3 us (the filter then changes the unfiltered peaks by < 2 %), receiver
    x = 1 m, both triangular pulses, u_z and u_x, line load."""
    med = _medium(RHO, KB, GS)
    t_fk = np.arange(0, 3.0e-3 + 1e-12, 5e-6)
    tabs = [triangle_pulse(0.2e-3, F0), triangle_pulse(1e-3, F0)]
    t0 = time.time()
    fk = fk_reference((x,), t_fk, tabs, RHO, KB, GS, sigma=sigma)
    tfk = time.time() - t0
    dtf = sigma / 120
    tf = np.arange(0, 3.0e-3 + 10 * sigma, dtf)
    idx = np.rint(t_fk / dtf).astype(int)
    worst = 0.0
    for it, tab in enumerate(tabs):
        uz, ux = med.line_response(x, tf, tab)
        for comp, u, uf in (("uz", uz, fk["line"][0][it, 0]), ("ux", ux, fk["line"][1][it, 0])):
            us = _gauss_smooth(u, dtf, sigma)[idx]
            err = np.max(np.abs(us - uf)) / np.max(np.abs(us))
            filt = np.max(np.abs(us - u[idx])) / np.max(np.abs(u[idx]))
            worst = max(worst, err)
            if verbose:
                print("  strict FK: td=%.1f ms x=%g %s: err/peak %.2e  (filter effect %.2e)"
                      % (tab[0][-1] * 1e3, x, comp, err, filt))
    if verbose:
        print("  strict FK (sigma=%g us) worst %.2e, FK time %.0f s" % (sigma * 1e6, worst, tfk))
    return worst


# ---------------------------------------------------------------------------
#  Example plot
# ---------------------------------------------------------------------------
def plot_example(png="/tmp/lamb_example.png"):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    med = _medium(RHO, KB, GS)
    t = np.linspace(0, 4e-3, 2000)
    fig, axs = plt.subplots(2, 1, figsize=(9, 8), sharex=True)
    for ax, td in zip(axs, (1e-3, 0.2e-3)):
        tab = triangle_pulse(td, F0)
        ptab = (tab[0], tab[1] / (2 * BSTRIP))
        for x, col in zip(XREC, ("C0", "C1", "C2")):
            uz, ux = surface_response(x, t, tab, RHO, KB, GS)
            sz, _ = strip_surface_response(x, BSTRIP, t, ptab, RHO, KB, GS)
            ax.plot(t * 1e3, uz * 1e6, col, label="u_z line, x=%g m" % x)
            ax.plot(t * 1e3, sz * 1e6, col, ls="--", lw=0.8, label="u_z strip b=%g" % BSTRIP)
            ax.plot(t * 1e3, ux * 1e6, col, ls=":", lw=0.8, label="u_x line")
            for c in (med.cp, med.cs, med.cR):
                ax.axvline(x / c * 1e3, color=col, lw=0.3)
        ax.set_title("2-D Lamb problem, triangular pulse td=%g ms, F0=%g N/m (K=%g, G=%g, rho=%g)"
                     % (td * 1e3, F0, KB, GS, RHO), fontsize=9)
        ax.set_ylabel("displacement [um] (u_z + down)")
        ax.grid(alpha=0.3)
        ax.legend(fontsize=6, ncol=3)
    axs[-1].set_xlabel("t [ms]")
    fig.tight_layout()
    fig.savefig(png, dpi=120)
    plt.close(fig)
    return png


if __name__ == "__main__":
    args = sys.argv[1:]
    if "--plot" in args:
        i = args.index("--plot")
        png = args[i + 1] if i + 1 < len(args) else "/tmp/lamb_example.png"
        print("wrote", plot_example(png))
    if "--selftest" in args or "--strict" in args or not args:
        ok, _ = selftest()
        if "--strict" in args:
            w = strict_fk_check()
            ok = ok and w < 1e-3
            print("(c') strict FK check (sigma=3us): %.2e  %s" % (w, "PASS" if w < 1e-3 else "FAIL"))
        print("\nSELFTEST", "PASSED" if ok else "FAILED")
        sys.exit(0 if ok else 1)
