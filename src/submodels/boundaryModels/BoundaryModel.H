#pragma once
/*---------------------------------------------------------------------------*\
Description
    Boundary-model family. Each entry of `boundaries` in cloudProperties picks
    the model of one boundary by name. A boundary is either
      - a wall: a named set of wall particles made by setParticles
        (lagrangian/walls, tagged by wallId), which may move (WallMotion.H)
        and be removed at a given time (the gate of a column: `removeAt 0.2;`),
      - or a boundary without particles that makes images of the soil
        (symmetryPlane, periodic; ImageTransform.H),
      - or a boundary without particles that puts tractions on the soil
        particles next to it (quiet: soilAcceleration).
    A wall model owns what its particles mean for a soil particle next to
    them (its contact), as SPHinXsys's contact relations do:
      partners  the state a wall particle has in the soil particle's SPH sums
                (a ghost's velocity, density and stress, made from the soil
                particle's), used by every pair sum: momentum, density and
                velocity gradient, kernel correction, smoothing, wall loads;
      pushes    a force per unit mass on the soil particle outside the sums
                (a repulsive particle);
    and its checks, its warnings and whether the cloud keeps soil out of its
    plane (guardsPenetration; cloud/walls/PenetrationGuard.H).
    The pair loops (cloud/pairTerms) call partners and pushes once per soil
    particle and run of neighbouring particles of one wall, never per pair.

    A new boundary model is a folder with its class and one registration line
    (SGF_REGISTER(BoundaryModel, MyWall, "myWall", "...") in its .C file); the
    cloud knows no model by name (tests/unit/boundaryModels/PluginWall.C
    registers one from the test tree).

Usage
    boundaries
    {
        floor { type ghostParticles; slip noSlip; betaMax 1.5; }
        gate  { type ghostParticles; slip freeSlip; removeAt 0.0; }
        left  { type repulsive; D 10; r0 0.002; p1 12; p2 4; }
        mid   { type symmetryPlane; point (0 0 0); normal (1 0 0); }
        sides { type periodic; point (0 0 0); normal (1 0 0); period 0.1; }
        right { type quiet; point (2 0 0); normal (-1 0 0); }
    }
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"
#include "core/selection/Registry.H"
#include "submodels/boundaryModels/ImageTransform.H"
#include "submodels/boundaryModels/WallMotion.H"

#include <limits>
#include <memory>
#include <string>
#include <vector>

namespace sgf {

/// A soil particle as its wall pairs see it, at the evaluation time.
struct ContactCentre {
    Vec3 x, v;
    double rho = 0, c = 0; ///< density, sound speed
    SymmTensor P; ///< sigma / rho^2
    const SymmTensor* R = nullptr; ///< its pair-stress tensor (tensileInstability), or null: not needed
    const SymmTensor* Binv = nullptr; ///< its kernel correction B^-1, or null: not needed
    bool needStress = true; ///< false: the caller reads v and vol only (P, R, Binv may be left)
    bool needPushes = true; ///< false: the caller reads the partners only (no push is computed)
};

/// The wall particles, by particle index j (normal and distance at j - begin).
struct WallParticles {
    const Vec3* x = nullptr;
    const Vec3* v = nullptr; ///< the wall's velocity at each of its particles
    const double* m = nullptr;
    const Vec3* normal = nullptr; ///< unit normal of the wall plane, into the soil (zero: none)
    const double* distance = nullptr; ///< distance behind the wall plane
    long begin = 0;
    double dMin = 0; ///< floor of a soil particle's distance to the plane (half a spacing)
    double dt = 0; ///< the step the pushes act over (a wall friction's stick limit); 0: not known
};

/// A soil particle as a boundary that loads it sees it (loadsSoil), at the evaluation time.
struct SoilParticle {
    Vec3 x, v, x0; ///< position, velocity, start position
    double cp = 0, cs = 0; ///< its material's P- and S-wave speeds (small-strain moduli, rho0)
};

/// What a wall particle is in a soil particle's SPH sums.
struct WallPartner {
    Vec3 v; ///< in the continuity equation and the velocity gradient
    Vec3 vViscous; ///< in the dissipative terms: the artificial viscosity, the velocity smoothing
    double rho = 0, c = 0, vol = 0;
    SymmTensor P, R, Binv;
};

class BoundaryModel {
public:
    /// Constructor arguments: the boundary's dictionary, its name, the particle spacing.
    using Registry = sgf::Registry<BoundaryModel, const Dictionary&, const std::string&, double>;
    static std::unique_ptr<BoundaryModel> New(const Dictionary& d, const std::string& name, double dx);

    BoundaryModel(const Dictionary& d, const std::string& name)
        : name_(name), removeAt_(d.getOrDefault<double>("removeAt", std::numeric_limits<double>::max())) {}
    virtual ~BoundaryModel() = default;
    const std::string& name() const { return name_; }
    /// True for a wall made of particles by setParticles; false for one that makes images.
    virtual bool hasParticles() const = 0;
    /// Lines for the solver's banner (warnings about a risky setting); none by default.
    virtual std::vector<std::string> notes() const { return {}; }

    // ---- walls made of particles ----
    /// Time at which the wall's particles are deleted (infinity: never).
    double removeAt() const { return removeAt_; }
    /// The wall's prescribed motion (at rest by default).
    const WallMotion& motion() const { return motion_; }
    /// The partners that wall particles j[0..n) are for centre a in its SPH sums, into out;
    /// false when the wall's particles do not enter the sums (out is then untouched).
    virtual bool partners(const ContactCentre& a, const WallParticles& w, const int* j, int n, WallPartner* out) const {
        return false;
    }
    /// Forces per unit mass on centre a from wall particles j[0..n) (r2: squared distances),
    /// one per particle into out; false when the wall pushes nothing.
    virtual bool pushes(const ContactCentre& a, const WallParticles& w, const int* j, const double* r2, int n,
                        Vec3* out) const {
        return false;
    }
    /// True when the cloud should keep soil out of the wall's plane (a planar, translating wall).
    virtual bool guardsPenetration() const { return false; }
    /// Checks of the wall against its particles (`planar`: they carry wall normals); an error
    /// names the wall's dictionary `d`.
    virtual void checkParticles(bool planar, const Dictionary& d) {}

    // ---- boundaries without particles ----
    /// How they make images (applied in this order).
    virtual std::vector<ImageTransform> imageTransforms() const { return {}; }
    /// Checks against the soil's start positions x[0..nSoil) and the kernel reach.
    virtual void checkSoil(const std::vector<Vec3>& x, std::size_t nSoil, double reach, const Dictionary& d) const {}
    /// True for a boundary that moves soil particles back into its box (periodic).
    virtual bool wraps() const { return false; }
    /// Put x back into the box; returns the shift applied (zero: none).
    virtual Vec3 wrap(Vec3& x) const { return {}; }

    // ---- boundaries without particles that load the soil next to them ----
    /// True for a boundary that puts tractions on soil particles (instead of making images).
    virtual bool loadsSoil() const { return false; }
    /// How far into the soil soil particle x is (negative: outside); it is loaded while this is
    /// below soilReach().
    virtual double soilDistance(const Vec3& x) const { return std::numeric_limits<double>::max(); }
    virtual double soilReach() const { return 0; }
    /// True when soilDistance is of the particles' start positions x0 (a boundary moving with the
    /// soil beside it), false for their current positions.
    virtual bool loadsByStartPosition() const { return false; }
    /// The acceleration the boundary gives soil particle s at time t (while within reach).
    virtual Vec3 soilAcceleration(const SoilParticle& s, double t) const { return {}; }
    /// Of the power that acceleration gives s (per unit mass, a . v), the part prescribed motions
    /// and loads put in (zero for none); the rest is what the boundary absorbs.
    virtual double soilInputPower(const SoilParticle& s, double t) const { return 0; }
    /// The largest speed an incoming motion gives the soil it loads (the run guards' bound); 0 for none.
    virtual double incomingSpeed() const { return 0; }

protected:
    /// The `normal` entry made unit length (an error naming it when it is zero).
    static Vec3 unitNormal(const Dictionary& d);
    /// Read `velocity` and `rotation` (WallMotion.H): walls that can move call it.
    void readMotion(const Dictionary& d) { motion_ = WallMotion(d); }
    std::string name_;
    double removeAt_;
    WallMotion motion_;
};

} // namespace sgf
