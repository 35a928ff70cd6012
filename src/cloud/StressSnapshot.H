#pragma once
/*---------------------------------------------------------------------------*\
Description
    The stress and the constitutive models' named state of the soil, kept and
    put back by index range (each thread its own particles): the state before
    the leap-frog's stress prediction, and the saved state of two-stage
    integrators (SphCloud::saveState).
\*---------------------------------------------------------------------------*/
#include "particles/ParticleFields.H"

#include <map>
#include <string>
#include <vector>

namespace sgf {

struct StressSnapshot {
    std::vector<SymmTensor> sigma;
    std::map<std::string, std::vector<double>> scalar;
    std::map<std::string, std::vector<SymmTensor>> tensor;

    /// Room for the soil's state (nSigma: stress entries, 0 for the soil's count).
    void size(const ParticleFields& f, std::size_t nSigma = 0);
    /// Keep particles [b, e) of f.
    void copyFrom(const ParticleFields& f, long b, long e);
    /// Put particles [b, e) back into f.
    void restoreTo(ParticleFields& f, long b, long e) const;
    /// Exchange the arrays with f's (the state kept back in f without a copy; the snapshot
    /// then holds f's values).
    void swapWith(ParticleFields& f);
};

} // namespace sgf
