#pragma once
/*---------------------------------------------------------------------------*\
Description
    Particle-count-balanced recursive coordinate bisection: the particles of
    a part that is to become d subdomains are cut across the longest side of
    their bounding box (x before y before z on a tie) into floor(d/2) and
    ceil(d/2) shares of subdomains, with as many particles as those shares of
    its count (Partition.H balancedCuts), and each side again, until every part
    is one subdomain. Any numberOfSubdomains, no subdivisions to choose; the
    parts follow the particles, so a run-out's deposit is balanced too when a
    run is rebalanced.

Usage (system/decomposeParDict)
    numberOfSubdomains 6;
    method       recursiveBisection;

    | keyword | meaning                                         | default |
    | (none)  | recursiveBisectionCoeffs, if given, must be empty | -     |
\*---------------------------------------------------------------------------*/
#include "parallel/decomposition/DecompositionMethod.H"

namespace sgf {

class RecursiveBisection : public DecompositionMethod {
public:
    RecursiveBisection(const Dictionary& coeffs, int nDomains);
    Partition fit(const std::vector<Vec3>& points) const override;

private:
    int build(Partition& p, const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx, int first,
              int count) const;
};

} // namespace sgf
