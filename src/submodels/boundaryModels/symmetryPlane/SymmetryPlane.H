#pragma once
/*---------------------------------------------------------------------------*\
Description
    Symmetry plane: soil particles within reach of the plane are mirrored into
    image particles (position, velocity and stress reflected by R = I - 2nn),
    rebuilt with the neighbour list and refreshed every evaluation. Exact for a
    symmetric problem, so a quarter of an axisymmetric scene costs a quarter.
    Several planes compose (the images of one are mirrored by the next: corners).

Usage
    xSymmetry { type symmetryPlane; point (0 0 0); normal (1 0 0); }

    | keyword | meaning                          | default |
    | point   | a point on the plane             | -       |
    | normal  | plane normal (towards the soil)  | -       |
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "submodels/boundaryModels/BoundaryModel.H"

namespace sgf {

class SymmetryPlane : public BoundaryModel {
public:
    SymmetryPlane(const Dictionary& d, const std::string& name, double dx);
    bool hasParticles() const override { return false; }
    const Vec3& point() const { return p_; }
    const Vec3& normal() const { return n_; }

    double distance(const Vec3& x) const { return dot(x - p_, n_); }
    /// R s R with R = I - 2 n n.
    std::vector<ImageTransform> imageTransforms() const override;

private:
    Vec3 p_, n_;
};

} // namespace sgf
