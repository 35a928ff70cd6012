#include "sph/WallContacts.H"

namespace sgf {

void gatherWallContacts(const WallContacts& walls, const ContactCentre& a, const PairRanges& nb, WallBuffers& buf) {
    const std::size_t n = static_cast<std::size_t>(nb.wallEnd - nb.soilEnd);
    if (buf.partners.size() < n) {
        buf.partners.resize(n);
        buf.pushes.resize(n);
        buf.acts.resize(n);
    }
    forEachWallRun(
        nb, [&](int j) { return walls.wallOf[j]; },
        [&](int w, int q, int e) {
            const BoundaryModel& m = *walls.models[w];
            const int k = q - nb.soilEnd;
            const bool p = m.partners(a, walls.particles, nb.j + q, e - q, buf.partners.data() + k);
            const bool s =
                a.needPushes && m.pushes(a, walls.particles, nb.j + q, nb.r2 + q, e - q, buf.pushes.data() + k);
            const unsigned char acts = (p ? WallBuffers::partner : 0) | (s ? WallBuffers::push : 0);
            for (int i = k; i < e - nb.soilEnd; ++i) buf.acts[i] = acts;
        });
}

} // namespace sgf
