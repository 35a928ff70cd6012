#pragma once
/*---------------------------------------------------------------------------*\
Description
    Pressure loads on a free surface (the overburden on top of the vane
    sample, the study's 3.5.1): the soil particles whose start position lies
    in a box take the force -p A n each, A = dx^(D-1) the face of their
    lattice cell on the surface, n the outward normal of the surface. They are
    chosen by their start position (x - displacement), so a restart loads the
    same particles. A case without surfaceLoads has no such term.

Usage (constant/cloudProperties)
    surfaceLoads
    {
        overburden { type pressure; p 1.2e3; normal (0 0 1); min (-1 -1 0.105); max (1 1 1); }
    }

    | keyword  | meaning                                        | default |
    | type     | pressure                                       | -       |
    | p        | pressure [Pa] (> 0 pushes into the soil)       | -       |
    | normal   | outward normal of the loaded surface           | -       |
    | min, max | box of start positions of the loaded particles | -       |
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
    /// dv/dt += F/m of the loaded particles.
    void addTo(ParticleFields& f) const;
    /// Work the loads have done since the particles were made: sum F . (x - x0) [J].
    double work(const ParticleFields& f) const;
    /// One line per load for the banner.
    std::vector<std::string> describe() const { return notes_; }

private:
    std::vector<std::size_t> particle_;
    std::vector<Vec3> force_;
    std::vector<std::string> notes_;
};

} // namespace sgf
