#pragma once
/*---------------------------------------------------------------------------*\
Description
    Cubic B-spline kernel (Monaghan & Lattanzio 1985), docs/theory.md Eq. 1.1:
        W(q) = aD { 1 - 1.5q^2 + 0.75q^3  (0<=q<1);  0.25(2-q)^3 (1<=q<2);  0 }
    aD = 10/(7 pi h^2) in 2-D, 1/(pi h^3) in 3-D; support 2h.

Usage
    kernel { type cubicSpline; }     // h = smoothingLengthRatio dx (cloudProperties)

    | keyword | meaning                          | default |
    | type    | cubicSpline                      | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/kernels/Kernel.H"

#include <cmath>

namespace sgf {

class CubicSpline : public KernelBase<CubicSpline> {
public:
    CubicSpline(const Dictionary& d, int dim, double h);
    double support() const override { return 2.0; }
    double norm() const { return norm_; }
    static double w(double q) {
        if (q < 1.0) return 1.0 - 1.5 * q * q + 0.75 * q * q * q;
        if (q < 2.0) {
            const double t = 2.0 - q;
            return 0.25 * t * t * t;
        }
        return 0.0;
    }
    static double dwdq(double q) {
        if (q < 1.0) return -3.0 * q + 2.25 * q * q;
        if (q < 2.0) {
            const double t = 2.0 - q;
            return -0.75 * t * t;
        }
        return 0.0;
    }

private:
    double norm_;
};

} // namespace sgf
