#pragma once
/*---------------------------------------------------------------------------*\
Description
    OpenFOAM's `simple` decomposition: nx x ny x nz boxes, the cuts of each
    direction placed on all the particles' coordinates in that direction so
    that each slab holds an equal share (Partition.H balancedCuts). Processor
    of box (i, j, k): i + nx (j + ny k).

Usage (system/decomposeParDict)
    method       simple;
    simpleCoeffs { n (2 2 1); }

    | keyword | meaning                                           | default |
    | n       | subdivisions (nx ny nz), product numberOfSubdomains | -     |
    | delta   | OpenFOAM's skew against ties; accepted, not used: | -       |
    |         | cuts fall between distinct coordinates            |         |
\*---------------------------------------------------------------------------*/
#include "parallel/decomposition/DecompositionMethod.H"

namespace sgf {

class Simple : public DecompositionMethod {
public:
    Simple(const Dictionary& coeffs, int nDomains);
    Partition fit(const std::vector<Vec3>& points) const override;

private:
    std::vector<int> n_;
};

} // namespace sgf
