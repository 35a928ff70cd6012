#pragma once
/*---------------------------------------------------------------------------*\
Description
    The particles a process needs from the others in a parallel run
    (core/Pstream/Pstream.H; docs/parallel.md):

    migrate   at a neighbour-list rebuild, every soil particle whose owner
              (the decomposition's cuts, parallel/decomposition/Partition.H)
              is another process goes there with its whole state (fields,
              rates, model state); the arrivals are appended to the soil in
              the order of the sending process and of their place there, so
              a run is the same from run to run;
    build     then each process sends its soil within `reach` (the kernel's
              support plus the neighbour skin) of another process's soil
              box to it; those copies are the halo, stored after the walls
              (ParticleFields [haloBegin(), imagesBegin()));
    refresh   at every rate evaluation the same particles' state again
              (position, velocity, density, stress, rates), into the same
              places, talking only to the processes of the build at its sizes;
              refreshField does it for one per-particle array.

    Wall particles are not exchanged: every process holds all of them (their
    partners are made from the soil particle next to them, BoundaryModel.H),
    and writes those its cuts give it.

Usage
    Halo halo;
    halo.migrate(f, partition);   // after f.resize(f.haloBegin())
    halo.build(f, reach);
    ...
    halo.refresh(f);
\*---------------------------------------------------------------------------*/
#include "parallel/decomposition/Partition.H"
#include "particles/ParticleFields.H"

#include <cstddef>
#include <vector>

namespace sgf {

class Halo {
public:
    /// Send the soil particles of other owners away and take those that are this process's.
    /// Drops the halo and images (f.resize(f.haloBegin())). Returns the particles sent.
    long migrate(ParticleFields& f, const Partition& p);
    /// The send lists and the halo for the soil as it is now (after migrate).
    void build(ParticleFields& f, double reach);
    /// The halo's state from its owners (collective).
    void refresh(ParticleFields& f) const;
    /// One per-particle array's halo values from their owners (size >= f.imagesBegin()).
    template <class T> void refreshField(const ParticleFields& f, std::vector<T>& v) const;

    std::size_t nReceived() const { return nReceived_; }

private:
    std::vector<std::vector<int>> send_; ///< per process: the soil particles it gets
    std::vector<std::size_t> recvBegin_, recvCount_; ///< per process: where its halo particles are
    std::size_t nReceived_ = 0;
};

} // namespace sgf
