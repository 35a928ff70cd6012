#pragma once
/*---------------------------------------------------------------------------*\
Description
    How a boundary without particles makes image particles: the soil (and the
    images made before) within reach of a plane, 0 <= (x - point).normal <=
    reach, is copied either mirrored in the plane (symmetryPlane: position,
    velocity and stress reflected by R = I - 2nn) or translated by `shift`
    (periodic: velocity and stress unchanged). The cloud keeps one list of
    these, in the order of the boundaries, so images of images (corners)
    follow from applying them in turn.
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

namespace sgf {

struct ImageTransform {
    Vec3 point, normal; ///< the plane the sources are selected by (unit normal, into the soil)
    bool reflect = true;
    Vec3 shift; ///< for a translation: added to the position
    /// Sources on the plane itself are not selected (0 < d): the upper face of a periodic pair,
    /// so that the copy the lower face makes of a particle on it (at d = 0 of the upper face)
    /// is not copied back onto the particle.
    bool openAtPlane = false;

    double distance(const Vec3& x) const { return dot(x - point, normal); }
    bool selects(const Vec3& x, double reach) const {
        const double d = distance(x);
        return (openAtPlane ? d > 0 : d >= 0) && d <= reach;
    }
    Vec3 mapPoint(const Vec3& x) const { return reflect ? x - (2.0 * distance(x)) * normal : x + shift; }
    Vec3 mapVector(const Vec3& v) const { return reflect ? v - (2.0 * dot(v, normal)) * normal : v; }
    SymmTensor mapTensor(const SymmTensor& s) const { return reflect ? mirror(s, normal) : s; }
    /// The spin (w_yz, w_xz, w_xy) of the image: W' = R W R for a reflection R = I - 2nn.
    Vec3 mapSpin(const Vec3& w) const {
        if (!reflect) return w;
        // W as a full antisymmetric matrix, W_xy = w.z, W_xz = w.y, W_yz = w.x (jaumannIncrement)
        const double W[3][3] = {{0, w.z, w.y}, {-w.z, 0, w.x}, {-w.y, -w.x, 0}};
        const double n[3] = {normal.x, normal.y, normal.z};
        double R[3][3], T[3][3], M[3][3];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) R[a][b] = (a == b ? 1.0 : 0.0) - 2.0 * n[a] * n[b];
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                T[a][b] = 0;
                for (int k = 0; k < 3; ++k) T[a][b] += W[a][k] * R[k][b];
            }
        for (int a = 0; a < 3; ++a)
            for (int b = 0; b < 3; ++b) {
                M[a][b] = 0;
                for (int k = 0; k < 3; ++k) M[a][b] += R[a][k] * T[k][b];
            }
        return {M[1][2], M[0][2], M[0][1]};
    }
};

} // namespace sgf
