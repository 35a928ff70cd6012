#include "submodels/constitutiveModels/linearElastic/LinearElastic.H"

namespace sgf {

LinearElastic::LinearElastic(const Dictionary& d, int dim) : ConstitutiveModel(d, dim) {
    d.checkKeywords(commonKeywords());
}

void LinearElastic::correctStress(ParticleFields& f, const std::vector<int>& members, double dt) {
    const long n = static_cast<long>(members.size());
    const double K = el_.K, G = el_.G;
    for (long k = 0; k < n; ++k) {
        const int i = members[k];
        f.sigma[i] = elasticTrial(f.sigma[i], f.strainRate[i], f.spin[i], dt, K, G);
    }
}

SGF_REGISTER(ConstitutiveModel, LinearElastic, "linearElastic", "hypoelastic linear elasticity")

} // namespace sgf
