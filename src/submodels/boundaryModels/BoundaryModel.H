#pragma once
/*---------------------------------------------------------------------------*\
Description
    Boundary-model family. A wall is a named set of wall particles made by
    setParticles (lagrangian/walls, tagged by wallId) or, for a symmetry plane,
    a plane with no particles. Each entry of `boundaries` in cloudProperties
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
    }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"

#include <limits>
#include <memory>

namespace sgf {

enum class BoundaryKind { ghost, repulsive, symmetry };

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

protected:
    std::string name_;
    double removeAt_;
};

} // namespace sgf
