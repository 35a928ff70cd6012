#pragma once
/*---------------------------------------------------------------------------*\
Description
    Loads on a free surface: a pressure (the overburden on top of the vane
    sample, the study's 3.5.1) or a traction vector (a shear pulse), constant
    or with a time history (the impulse on the half-space, the study's
    4.5.2). The soil particles whose start position lies in a box take the
    force F_i(t) = f(t) A (-p n) or f(t) A t_vec, A = dx^(D-1) the face of
    their lattice cell on the surface (per metre of depth in 2-D), n the
    outward normal of the surface, f(t) the history's factor (1 without
    one). They are chosen by their start position (x - displacement), so a
    restart loads the same particles. A case without surfaceLoads has no
    such term.

Usage (constant/cloudProperties)
    surfaceLoads
    {
        overburden { type pressure; p 1.2e3; normal (0 0 1); min (-1 -1 0.105); max (1 1 1); }
        pulse
        {
            type pressure; p 1e6; normal (0 1 0); min (0 0.99 -1); max (0.05 1.01 1);
            history triangle (0 0.5e-3 1e-3);        // start, peak, end [s]: f rises 0 -> 1 -> 0
        }
        kick { type traction; traction (1e5 0 0); min (...); max (...); history table ((0 0) (1e-3 1) (2e-3 0)); }
    }

    | keyword  | meaning                                                  | default |
    | type     | pressure or traction                                     | -       |
    | p        | pressure [Pa] (> 0 pushes into the soil)                 | -       |
    | normal   | pressure: outward normal of the loaded surface           | -       |
    | traction | traction: the force per unit area on the soil [Pa]       | -       |
    | min, max | box of start positions of the loaded particles           | -       |
    | history  | triangle (t0 tPeak t1), or table ((t f) ...) linear between its points, 0 outside | f = 1 |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "particles/ParticleFields.H"

#include <string>
#include <vector>

namespace sgf {

class SurfaceLoads {
public:
    SurfaceLoads() = default;
    /// Read `surfaceLoads { }` and choose the particles (soil of f, spacing dx, dimension dim).
    SurfaceLoads(const Dictionary& d, const ParticleFields& f, double dx, int dim);
    bool empty() const { return particle_.empty(); }
    /// dv/dt += F(t)/m of the loaded particles; the work of loads with a history is summed here
    /// (F(t) . v over the time since the last call).
    void addTo(ParticleFields& f, double t) const;
    /// Work the loads have done: sum F . (x - x0) for constant loads [J], plus the summed work
    /// of those with a history (since this run started).
    double work(const ParticleFields& f) const;
    /// Their total force at time t [N; per metre in 2-D].
    Vec3 force(double t) const;
    /// Their power at time t for soil velocities v, sum F(t) . v [W].
    double power(const std::vector<Vec3>& v, double t) const;
    /// One line per load for the banner.
    std::vector<std::string> describe() const { return notes_; }

private:
    struct History {
        std::vector<double> t, f; ///< empty: constant 1
        double at(double time) const;
    };
    std::vector<std::size_t> particle_;
    std::vector<Vec3> force_;
    std::vector<int> history_; ///< per particle: index into histories_, or -1
    /// Each history's factor at t once per call, after 1 for the constant loads (history_ + 1 indexes it).
    std::vector<double> factors(double t) const;
    std::vector<History> histories_;
    std::vector<std::string> notes_;
    mutable double timedWork_ = 0, lastTime_ = -1;
};

} // namespace sgf
