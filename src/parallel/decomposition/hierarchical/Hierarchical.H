#pragma once
/*---------------------------------------------------------------------------*\
Description
    OpenFOAM's `hierarchical` decomposition: the particles cut into n[first]
    equal shares along the first direction of `order`, each share into equal
    shares along the second, each of those along the third (Partition.H
    balancedCuts). Processor of part (i, j, k) (x, y, z indices):
    i + nx (j + ny k).

Usage (system/decomposeParDict)
    method             hierarchical;
    hierarchicalCoeffs { n (2 2 1); order xyz; }

    | keyword | meaning                                            | default |
    | n       | subdivisions (nx ny nz), product numberOfSubdomains | -      |
    | order   | the order of the directions: xyz, xzy, yxz, ...    | xyz     |
    | delta   | accepted, not used (as simple)                     | -       |
\*---------------------------------------------------------------------------*/
#include "parallel/decomposition/DecompositionMethod.H"

#include <array>

namespace sgf {

class Hierarchical : public DecompositionMethod {
public:
    Hierarchical(const Dictionary& coeffs, int nDomains);
    Partition fit(const std::vector<Vec3>& points) const override;

private:
    std::vector<int> n_;
    std::array<int, 3> order_{0, 1, 2};
    int build(Partition& p, const std::vector<Vec3>& pts, const std::vector<std::size_t>& idx, int level,
              std::array<int, 3> index) const;
};

} // namespace sgf
