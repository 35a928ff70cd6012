#pragma once
/*---------------------------------------------------------------------------*\
Description
    Wendland C2 kernel (Wendland 1995; Dehnen & Aly 2012), support 2h:
        W(q) = aD (1 - q/2)^4 (2q + 1),  0 <= q < 2
    aD = 7/(4 pi h^2) in 2-D, 21/(16 pi h^3) in 3-D. Free of the pairing
    instability of the cubic spline.

Usage
    kernel { type wendlandC2; }     // h = smoothingLengthRatio dx (cloudProperties)

    | keyword | meaning                          | default |
    | type    | wendlandC2                       | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/kernels/Kernel.H"

namespace sgf {

class WendlandC2 : public KernelBase<WendlandC2> {
public:
    WendlandC2(const Dictionary& d, int dim, double h);
    double support() const override { return 2.0; }
    double norm() const { return norm_; }
    static double w(double q) {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q, t2 = t * t;
        return t2 * t2 * (2.0 * q + 1.0);
    }
    static double dwdq(double q) {
        if (q >= 2.0) return 0.0;
        const double t = 1.0 - 0.5 * q;
        return -5.0 * q * t * t * t;
    }

private:
    double norm_;
};

} // namespace sgf
