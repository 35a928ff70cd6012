#include "cloud/walls/PenetrationGuard.H"

#include <algorithm>
#include <cmath>

namespace sgf {

void PenetrationGuard::build(const std::vector<Vec3>& x, std::size_t first, const std::vector<Vec3>& normal,
                             const std::vector<double>& distance, const std::vector<int>& wallId, int nWalls,
                             const std::vector<char>& skip) {
    planes_.clear();
    const double big = 1e300;
    for (int w = 0; w < nWalls; ++w) {
        if (w < static_cast<int>(skip.size()) && skip[w]) continue;
        Plane p{Vec3{}, 0.0, Vec3{big, big, big}, Vec3{-big, -big, -big}, w, Vec3{}};
        bool any = false, planar = true;
        double scale = 0;
        for (std::size_t k = 0; k < normal.size(); ++k) {
            if (wallId[first + k] != w) continue;
            const Vec3& xk = x[first + k];
            const double off = dot(xk, normal[k]) + distance[k];
            if (!any) {
                p.n = normal[k];
                p.offset = off;
                any = true;
            } else if (mag2(normal[k] - p.n) > 1e-12 || std::abs(off - p.offset) > 1e-9 * (1.0 + std::abs(off)))
                planar = false;
            scale = std::max(scale, distance[k]);
            p.lo = {std::min(p.lo.x, xk.x), std::min(p.lo.y, xk.y), std::min(p.lo.z, xk.z)};
            p.hi = {std::max(p.hi.x, xk.x), std::max(p.hi.y, xk.y), std::max(p.hi.z, xk.z)};
        }
        if (!any || !planar) continue;
        // the box reaches from the deepest layer to the plane itself (particles sit dx/2 behind it)
        for (int a = 0; a < 3; ++a) {
            const double na = p.n[a];
            if (na > 0.5) p.hi[a] = std::max(p.hi[a], p.offset * na);
            if (na < -0.5) p.lo[a] = std::min(p.lo[a], p.offset * na);
        }
        planes_.push_back(p);
    }
}

} // namespace sgf
