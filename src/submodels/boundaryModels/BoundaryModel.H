#pragma once
/*---------------------------------------------------------------------------*\
Description
    Boundary-model family. A wall is a named set of wall particles made by
    setParticles (lagrangian/walls, tagged by wallId) or, for a symmetry plane,
    a boundary with no particles that makes images of the soil (symmetryPlane,
    periodic; ImageTransform.H). Each entry of `boundaries` in cloudProperties
    picks the model of one wall by name; any wall may be removed at a given
    time (the gate of a column: `removeAt 0.2;`).
    The pair formulas are inline here so the solver's one interaction loop,
    compiled for the kinds a case uses, calls them without indirection.

Usage
    boundaries
    {
        floor { type ghostParticles; slip noSlip; betaMax 1.5; }
        gate  { type ghostParticles; slip freeSlip; removeAt 0.0; }
        left  { type repulsive; D 10; r0 0.002; p1 12; p2 4; }
        mid   { type symmetryPlane; point (0 0 0); normal (1 0 0); }
        sides { type periodic; point (0 0 0); normal (1 0 0); period 0.1; }
    }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"
#include "core/selection/Registry.H"
#include "submodels/boundaryModels/ImageTransform.H"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sgf {

enum class BoundaryKind { ghost, repulsive, symmetry, periodic };

class BoundaryModel {
public:
    /// Constructor arguments: the wall's dictionary, its name, the particle spacing.
    using Registry = sgf::Registry<BoundaryModel, const Dictionary&, const std::string&, double>;
    static std::unique_ptr<BoundaryModel> New(const Dictionary& d, const std::string& name, double dx);

    BoundaryModel(const Dictionary& d, const std::string& name)
        : name_(name), removeAt_(d.getOrDefault<double>("removeAt", std::numeric_limits<double>::max())) {}
    virtual ~BoundaryModel() = default;
    virtual BoundaryKind kind() const = 0;
    const std::string& name() const { return name_; }
    /// Time at which the wall's particles are deleted (infinity: never).
    double removeAt() const { return removeAt_; }
    /// For boundaries without particles: how they make images (applied in this order).
    virtual std::vector<ImageTransform> imageTransforms() const { return {}; }
    /// Lines for the solver's banner (warnings about a risky setting); none by default.
    virtual std::vector<std::string> notes() const { return {}; }

protected:
    /// The `normal` entry made unit length (an error naming it when it is zero).
    static Vec3 unitNormal(const Dictionary& d);
    std::string name_;
    double removeAt_;
};

} // namespace sgf
