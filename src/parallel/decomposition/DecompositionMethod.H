#pragma once
/*---------------------------------------------------------------------------*\
Description
    Decomposition-method family: how system/decomposeParDict splits a case's
    particles into numberOfSubdomains parts, with OpenFOAM's keywords. A
    method fits a Partition (a tree of axis-aligned cuts) to the particles;
    every particle, wall particle and later position then has its owner from
    the cuts alone. The methods count particles, never time anything, so a
    decomposition is the same on every machine.

Usage (system/decomposeParDict)
    numberOfSubdomains 4;
    method          recursiveBisection;     // or simple, hierarchical
    simpleCoeffs        { n (2 2 1); }
    hierarchicalCoeffs  { n (2 2 1); order xyz; }

    | keyword            | meaning                                        | default |
    | numberOfSubdomains | the number of processor folders (ranks)        | -       |
    | method             | simple, hierarchical, recursiveBisection       | -       |
    | <method>Coeffs     | the method's settings (or `coeffs`)            | {}      |
    | maxImbalance       | a parallel run refits the cuts to the particles | 0.1    |
    |                    | when a process holds more than 1 + this times  |         |
    |                    | the mean (at a neighbour rebuild)              |         |

    Other `<name>Coeffs` sub-dictionaries (scotchCoeffs, ...) are allowed and
    ignored, as OpenFOAM's dictionaries carry them.
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/selection/Registry.H"
#include "parallel/decomposition/Partition.H"

#include <memory>
#include <vector>

namespace sgf {

class DecompositionMethod {
public:
    /// (the method's coefficients, numberOfSubdomains)
    using Registry = sgf::Registry<DecompositionMethod, const Dictionary&, int>;
    /// The method of a decomposeParDict (its coefficients from <method>Coeffs or coeffs).
    static std::unique_ptr<DecompositionMethod> New(const Dictionary& decomposeParDict);

    explicit DecompositionMethod(int nDomains) : nDomains_(nDomains) {}
    virtual ~DecompositionMethod() = default;
    int nDomains() const { return nDomains_; }
    /// The cuts for these points (every point has an owner; a domain may be empty: decompose checks).
    virtual Partition fit(const std::vector<Vec3>& points) const = 0;

protected:
    int nDomains_;
};

struct Decomposition {
    Partition partition;
    std::vector<int> owner; ///< per point
    std::vector<std::size_t> counts; ///< points per domain
};

/// Fit the dictionary's method to `points` and assign them. A domain left without points is an
/// InputError at the dictionary's numberOfSubdomains, naming the domain, the counts and the method.
Decomposition decompose(const Dictionary& decomposeParDict, const std::vector<Vec3>& points);

/// maxImbalance of a decomposeParDict (default 0.1).
inline double maxImbalance(const Dictionary& d) { return d.getOrDefault<double>("maxImbalance", 0.1); }

/// numberOfSubdomains of a decomposeParDict (>= 1), with its keywords checked.
int numberOfSubdomains(const Dictionary& decomposeParDict);

/// `n (nx ny nz)` of a coefficients dictionary: positive, product = nDomains.
std::vector<int> subdivisions(const Dictionary& coeffs, int nDomains);

} // namespace sgf
