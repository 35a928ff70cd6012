#include "submodels/constitutiveModels/ConstitutiveModel.H"

#include <cmath>

namespace sgf {

SGF_REGISTER_FAMILY(ConstitutiveModel, "materials", "cloudProperties materials { <name> { type ...; } }", 20);

ElasticConstants ElasticConstants::read(const Dictionary& d) {
    const char* names[4] = {"E", "nu", "K", "G"};
    int n = 0;
    for (const char* k : names) n += d.found(k);
    if (n != 2) d.error("", "give exactly two elastic constants of E, nu, K, G (found " + std::to_string(n) + ")");
    ElasticConstants c;
    const bool hE = d.found("E"), hnu = d.found("nu"), hK = d.found("K"), hG = d.found("G");
    if (hnu) {
        const double nu = d.get<double>("nu");
        if (!(nu > -1.0 && nu < 0.5)) d.error("nu", "Poisson's ratio must lie in (-1, 0.5)");
        if (hE) {
            const double E = d.get<double>("E");
            c.K = E / (3 * (1 - 2 * nu));
            c.G = E / (2 * (1 + nu));
        } else if (hK) {
            c.K = d.get<double>("K");
            c.G = 3 * c.K * (1 - 2 * nu) / (2 * (1 + nu));
        } else {
            c.G = d.get<double>("G");
            c.K = 2 * c.G * (1 + nu) / (3 * (1 - 2 * nu));
        }
    } else if (hE && hK) {
        const double E = d.get<double>("E");
        c.K = d.get<double>("K");
        c.G = 3 * c.K * E / (9 * c.K - E);
    } else if (hE && hG) {
        const double E = d.get<double>("E");
        c.G = d.get<double>("G");
        c.K = E * c.G / (3 * (3 * c.G - E));
    } else {
        c.K = d.get<double>("K");
        c.G = d.get<double>("G");
    }
    if (!(c.K > 0 && c.G > 0)) d.error("", "elastic constants give non-positive K or G");
    return c;
}

std::vector<std::string> ConstitutiveModel::commonKeywords() { return {"type", "rho", "E", "nu", "K", "G"}; }

ConstitutiveModel::ConstitutiveModel(const Dictionary& d, int dim)
    : el_(ElasticConstants::read(d)), rho0_(d.get<double>("rho")), dim_(dim) {
    if (!(rho0_ > 0)) d.error("rho", "density must be positive");
}

std::unique_ptr<ConstitutiveModel> ConstitutiveModel::New(const Dictionary& d, int dim) {
    return Registry::lookup(d, "constitutive model")(d, dim);
}

} // namespace sgf
