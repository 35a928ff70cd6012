#pragma once
/*---------------------------------------------------------------------------*\
Description
    Keeps soil particles out of plane walls. Ghost particles push a particle
    back only through its own stress and the artificial viscosity; a particle
    at zero stress (cohesionless soil at the cone apex, a thin flowing front)
    feels almost nothing and can drift slowly into the wall layers, and once
    inside it is shot out by the ghosts behind it (measured: the 3-D
    rectangularColumn, a front particle crossed the side wall at 0.13 s and
    left at 9 m/s). The guard treats each plane wall as impenetrable: after the
    drift, a soil particle found inside a wall's layer (the box of its wall
    particles) is reflected to the fluid side of the plane and loses the
    velocity component into the wall, relative to the wall if it moves (a
    perfectly plastic impact, as a rigid wall gives).

    A wall is guarded when all its particles share one normal and one plane
    (setParticles' box walls and gates); other walls are left to the ghosts.
    The count of corrections is reported, so a case that relies on it shows.
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

#include <vector>

namespace sgf {

class PenetrationGuard {
public:
    struct Plane {
        Vec3 n; ///< unit normal, towards the soil
        double offset; ///< plane: dot(x, n) = offset
        Vec3 lo, hi; ///< box of the wall's particles (the layer the soil must not enter)
        int wall = -1; ///< wall id
        Vec3 velocity; ///< the wall's translation velocity
    };

    /// Planes of the walls from their particles (x, normal, distance to the plane, wall id);
    /// walls listed in `skip` (removed) and walls that are not planar get no plane.
    void build(const std::vector<Vec3>& x, std::size_t first, const std::vector<Vec3>& normal,
               const std::vector<double>& distance, const std::vector<int>& wallId, int nWalls,
               const std::vector<char>& skip);

    /// Push particle (x, v) out of every guarded wall it is inside; true if it was.
    bool apply(Vec3& x, Vec3& v) const {
        bool hit = false;
        for (const Plane& p : planes_) {
            if (x.x < p.lo.x || x.x > p.hi.x || x.y < p.lo.y || x.y > p.hi.y || x.z < p.lo.z || x.z > p.hi.z) continue;
            const double d = dot(x, p.n) - p.offset;
            if (d >= 0.0) continue;
            x -= (2.0 * d) * p.n;
            const double vn = dot(v - p.velocity, p.n); // relative to a moving wall
            if (vn < 0.0) v -= vn * p.n;
            hit = true;
        }
        return hit;
    }
    const std::vector<Plane>& planes() const { return planes_; }
    /// Translation velocity of wall `wall` (its particles move with it).
    void setVelocity(int wall, const Vec3& v) {
        for (Plane& p : planes_)
            if (p.wall == wall) p.velocity = v;
    }
    /// Move the plane of wall `wall` by d (a translating wall).
    void translate(int wall, const Vec3& d) {
        for (Plane& p : planes_)
            if (p.wall == wall) {
                p.offset += dot(d, p.n);
                p.lo += d;
                p.hi += d;
            }
    }

private:
    std::vector<Plane> planes_;
};

} // namespace sgf
