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
    Vec3 shift;         ///< for a translation: added to the position

    double distance(const Vec3& x) const { return dot(x - point, normal); }
    bool selects(const Vec3& x, double reach) const {
        const double d = distance(x);
        return d >= 0 && d <= reach;
    }
    Vec3 mapPoint(const Vec3& x) const { return reflect ? x - (2.0 * distance(x)) * normal : x + shift; }
    Vec3 mapVector(const Vec3& v) const { return reflect ? v - (2.0 * dot(v, normal)) * normal : v; }
    SymmTensor mapTensor(const SymmTensor& s) const { return reflect ? mirror(s, normal) : s; }
};

} // namespace sgf
