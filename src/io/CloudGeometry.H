#pragma once
/*---------------------------------------------------------------------------*\
Description
    The geometry facts setParticles records with the clouds
    (<time>/uniform/lagrangian/<cloud>/cloudProperties: dimension;
    particleSpacing; materials (...); walls (...)), which the solver reads
    back with them (cloud/CaseState.H: readCloudGeometry).
\*---------------------------------------------------------------------------*/
#include <string>
#include <vector>

namespace sgf {

/// Geometry facts setParticles records with the clouds (uniform/lagrangian/<cloud>/cloudProperties).
struct CloudGeometry {
    int dim = 2;
    double spacing = 0; ///< particle spacing dx [m]
    std::vector<std::string> materialNames; ///< material index -> name
    std::vector<std::string> wallNames; ///< wall id -> name
};

} // namespace sgf
