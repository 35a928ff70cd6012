#pragma once
/*---------------------------------------------------------------------------*\
Description
    What the interaction loop reads of a neighbour, packed in one record per
    particle (88 bytes in 2-D, 128 in 3-D) so that a pair costs one or two
    cache lines instead of a load from each of seven arrays. Filled once per
    rate evaluation, with the leap-frog prediction to the evaluation time
    folded in (Eq. 2-21: v, rho and sigma of the half step advanced by dt/2
    with the last rates), so the prediction needs no save and restore of the
    particle state and no second constitutive update.
        soil:   x, v, m, vol = m/rho, rho, c, P = sigma/rho^2
        walls:  x, v (the wall's), m; the rest is taken from the soil particle
        images: the source's record reflected by its symmetry plane
    In 2-D only the in-plane stress components enter the momentum equation,
    so P holds (xx xy yy); in 3-D (xx xy xz yy yz zz).
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

namespace sgf {

template <int D> struct PackedParticle;

template <> struct PackedParticle<2> {
    double x, y, vx, vy, m, vol, rho, c;
    double Pxx, Pxy, Pyy;
    Vec3 pos() const { return {x, y, 0.0}; }
    Vec3 vel() const { return {vx, vy, 0.0}; }
    SymmTensor P() const { return {Pxx, Pxy, 0.0, Pyy, 0.0, 0.0}; }
    void setPos(const Vec3& p) {
        x = p.x;
        y = p.y;
    }
    void setVel(const Vec3& v) {
        vx = v.x;
        vy = v.y;
    }
    void setP(const SymmTensor& s) {
        Pxx = s.xx;
        Pxy = s.xy;
        Pyy = s.yy;
    }
};

template <> struct PackedParticle<3> {
    double x, y, z, vx, vy, vz, m, vol, rho, c;
    double Pxx, Pxy, Pxz, Pyy, Pyz, Pzz;
    Vec3 pos() const { return {x, y, z}; }
    Vec3 vel() const { return {vx, vy, vz}; }
    SymmTensor P() const { return {Pxx, Pxy, Pxz, Pyy, Pyz, Pzz}; }
    void setPos(const Vec3& p) {
        x = p.x;
        y = p.y;
        z = p.z;
    }
    void setVel(const Vec3& v) {
        vx = v.x;
        vy = v.y;
        vz = v.z;
    }
    void setP(const SymmTensor& s) {
        Pxx = s.xx;
        Pxy = s.xy;
        Pxz = s.xz;
        Pyy = s.yy;
        Pyz = s.yz;
        Pzz = s.zz;
    }
};

} // namespace sgf
