#include "cloud/StressSnapshot.H"

#include <algorithm>

namespace sgf {

void StressSnapshot::size(const ParticleFields& f, std::size_t nSigma) {
    const std::size_t n = f.nSoil;
    sigma.resize(nSigma ? nSigma : n);
    for (const auto& kv : f.scalarState) scalar[kv.first].resize(n);
    for (const auto& kv : f.tensorState) tensor[kv.first].resize(n);
}

void StressSnapshot::copyFrom(const ParticleFields& f, long b, long e) {
    std::copy(f.sigma.begin() + b, f.sigma.begin() + e, sigma.begin() + b);
    for (const auto& kv : f.scalarState)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, scalar.at(kv.first).begin() + b);
    for (const auto& kv : f.tensorState)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, tensor.at(kv.first).begin() + b);
}

void StressSnapshot::restoreTo(ParticleFields& f, long b, long e) const {
    std::copy(sigma.begin() + b, sigma.begin() + e, f.sigma.begin() + b);
    for (const auto& kv : scalar)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, f.scalarState.at(kv.first).begin() + b);
    for (const auto& kv : tensor)
        std::copy(kv.second.begin() + b, kv.second.begin() + e, f.tensorState.at(kv.first).begin() + b);
}

void StressSnapshot::swapWith(ParticleFields& f) {
    f.sigma.swap(sigma);
    for (auto& kv : f.scalarState) kv.second.swap(scalar.at(kv.first));
    for (auto& kv : f.tensorState) kv.second.swap(tensor.at(kv.first));
}

} // namespace sgf
