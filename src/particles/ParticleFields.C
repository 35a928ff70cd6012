#include "particles/ParticleFields.H"

namespace sgf {

std::vector<double>& ParticleFields::addScalar(const std::string& name, double v0) {
    auto it = scalarState.find(name);
    if (it != scalarState.end()) return it->second;
    return scalarState.emplace(name, std::vector<double>(nSoil, v0)).first->second;
}

std::vector<SymmTensor>& ParticleFields::addSymmTensor(const std::string& name) {
    auto it = tensorState.find(name);
    if (it != tensorState.end()) return it->second;
    return tensorState.emplace(name, std::vector<SymmTensor>(nSoil)).first->second;
}

void ParticleFields::resize(std::size_t n) {
    x.resize(n);
    v.resize(n);
    x0.resize(n);
    m.resize(n);
    rho.resize(n);
    sigma.resize(n);
    material.resize(n);
    origId.resize(n);
    dvdt.resize(n);
    drhodt.resize(n);
    strainRate.resize(n);
    spin.resize(n);
    imageSource.resize(n, -1);
    imagePlane.resize(n, -1);
}

std::size_t ParticleFields::append(const Vec3& pos, double mass, double density, int mat, long id) {
    const std::size_t i = size();
    resize(i + 1);
    x[i] = pos;
    x0[i] = pos;
    m[i] = mass;
    rho[i] = density;
    material[i] = mat;
    origId[i] = id;
    return i;
}

void ParticleFields::compact(const std::vector<char>& keep) {
    const std::size_t nReal = nSoil + nWall;
    std::size_t k = 0, newSoil = 0;
    for (std::size_t i = 0; i < nReal; ++i) {
        if (!keep[i]) continue;
        if (k != i) {
            x[k] = x[i];
            v[k] = v[i];
            x0[k] = x0[i];
            m[k] = m[i];
            rho[k] = rho[i];
            sigma[k] = sigma[i];
            material[k] = material[i];
            origId[k] = origId[i];
            if (i < nSoil) {
                dvdt[k] = dvdt[i];
                drhodt[k] = drhodt[i];
                strainRate[k] = strainRate[i];
                spin[k] = spin[i];
                for (auto& f : scalarState) f.second[k] = f.second[i];
                for (auto& f : tensorState) f.second[k] = f.second[i];
            }
        }
        if (i < nSoil) ++newSoil;
        ++k;
    }
    nWall = k - newSoil;
    nSoil = newSoil;
    nHalo = 0;
    for (auto& f : scalarState) f.second.resize(nSoil);
    for (auto& f : tensorState) f.second.resize(nSoil);
    resize(k);
}

} // namespace sgf
