#pragma once
/*---------------------------------------------------------------------------*\
Description
    Inter-process communication, as OpenFOAM's Pstream: the library
    libsgfPstream.so comes in two builds with this one interface,
        dummy/Pstream.C   one process; -parallel is an error (the default)
        mpi/Pstream.C     MPI (Debian's OpenMPI), built when CMake finds MPI
    and etc/bashrc puts the MPI one first on LD_LIBRARY_PATH when it is
    installed (platforms/<arch>/lib/openmpi). Nothing here is called per
    particle: a parallel step makes a few reductions and one exchange of
    halo records per rate evaluation, and a serial run makes none, so the
    threaded build keeps its speed.

    Collective calls (every rank must make them, in the same order):
    reductions, exchanges, gathers.

Usage
    sgf::Pstream::init(argc, argv, args.found("parallel"));
    if (sgf::Pstream::parallel()) dt = sgf::Pstream::min(dt);
\*---------------------------------------------------------------------------*/
#include <cstddef>
#include <string>
#include <vector>

namespace sgf {
namespace Pstream {

/// Start the parallel run (MPI_Init) when `parallel`; a dummy build throws an InputError then.
void init(int& argc, char**& argv, bool parallel);
/// End it (MPI_Finalize); harmless when not started.
void finalize();
/// Stop every rank (after an error on one): MPI_Abort; exit(code) in a serial run.
[[noreturn]] void abort(int code);

bool parallel(); ///< a -parallel run with MPI started
int rank(); ///< this process (0 serial)
int nProcs(); ///< processes (1 serial)
bool master(); ///< rank 0
std::string library(); ///< "dummy" or "openmpi ..." (for the banner)

double min(double v);
double max(double v);
double sum(double v);
long sum(long v);
bool any(bool v); ///< true on every rank when true on some rank
/// Element-wise sums of v across ranks (in place).
void sum(std::vector<double>& v);
void sum(std::vector<long>& v);
/// Every rank's `v`, in rank order, on every rank.
std::vector<double> allGather(const std::vector<double>& v);
/// Every rank's `v` (of any length), concatenated in rank order, on every rank.
std::vector<double> allGatherv(const std::vector<double>& v);

/// Send send[r] to rank r (empty: nothing) and receive what each rank sends here (recv[r]).
/// Byte buffers; send.size() == nProcs(). Only ranks with a non-empty buffer either way talk
/// (counts are exchanged first).
void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv);
/// The same where each rank knows what it receives: recv[r] already has the size rank r sends
/// (a halo refresh: the counts of the last rebuild). Only those ranks talk; no count exchange.
void exchangeSized(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv);

/// Seconds spent in exchange() and the reductions so far (the halo and migration cost).
double commSeconds();

} // namespace Pstream
} // namespace sgf
