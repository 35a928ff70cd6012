#pragma once
/*---------------------------------------------------------------------------*\
Description
    Periodic boundary (OpenFOAM's cyclic, for particles): the soil occupies
    0 <= (x - point).normal < period, and what leaves through one face comes
    back through the other. The soil within reach of a face is copied, with its
    velocity and stress, to beyond the opposite face (ImageTransform.H), so the
    particles at a face see those at the other as neighbours; images are rebuilt
    with the neighbour list and refreshed every evaluation, as for a symmetry
    plane. A particle that has left the box is put back by one period when the
    lists are rebuilt; its displacement stays continuous (the start position
    moves with it). Two periodic boundaries (x and z) compose: corner images.

    The soil must fill the box: soil wider than the period is an error. A
    `surfaceLoads` box selects particles by their start position, which moves
    by whole periods with a wrapped particle: let a load box span the period.

    Walls crossing a periodic direction are not copied: give a wall plane along
    that direction an overhang (setParticles `overhang`) of at least the kernel
    reach beyond the box, as the simple-shear sample of tutorials/mkzCurves does.

Usage
    boundaries
    {
        sides { type periodic; point (0 0 0); normal (1 0 0); period 0.05; }
    }

    | keyword | meaning                                           | default |
    | point   | a point on the lower face                         | -       |
    | normal  | normal of the lower face, into the soil           | -       |
    | period  | distance between the faces [m] (> 2 kernel reach) | -       |
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "submodels/boundaryModels/BoundaryModel.H"

namespace sgf {

class Periodic : public BoundaryModel {
public:
    Periodic(const Dictionary& d, const std::string& name, double dx);
    bool hasParticles() const override { return false; }
    double period() const { return period_; }
    /// Distance from the lower face along the normal (the box is [0, period)).
    double distance(const Vec3& x) const { return dot(x - p_, n_); }
    /// The lower face's transform (its soil copied by +period) and the upper face's (by -period).
    std::vector<ImageTransform> imageTransforms() const override;
    /// Put x back into the box by whole periods; returns the shift applied (zero inside).
    Vec3 wrap(Vec3& x) const override;
    bool wraps() const override { return true; }
    /// The period must exceed twice the kernel reach, and the soil fit in it.
    void checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double reach, const Dictionary& d) const override;

private:
    Vec3 p_, n_;
    double period_ = 0;
};

} // namespace sgf
