// The one-process Pstream (Pstream.H): every rank is rank 0 of 1; -parallel is an error.
#include "core/Pstream/Pstream.H"

#include "core/error/Error.H"

#include <cstdlib>

namespace sgf {
namespace Pstream {

void init(int&, char**&, bool parallel) {
    if (parallel)
        throw InputError("-parallel: this sphGeoFoam was built without MPI (no libsgfPstream for MPI installed). "
                         "Install libopenmpi-dev openmpi-bin, run ./Allwmake again, and source etc/bashrc");
}
void finalize() {}
void abort(int code) { std::exit(code); }
bool parallel() { return false; }
int rank() { return 0; }
int nProcs() { return 1; }
bool master() { return true; }
std::string library() { return "dummy"; }
double min(double v) { return v; }
double max(double v) { return v; }
double sum(double v) { return v; }
long sum(long v) { return v; }
bool any(bool v) { return v; }
void sum(std::vector<double>&) {}
void sum(std::vector<long>&) {}
std::vector<double> allGather(const std::vector<double>& v) { return v; }
std::vector<double> allGatherv(const std::vector<double>& v) { return v; }
void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) {
    recv.assign(1, {});
    if (!send.empty()) recv[0] = send[0];
}
void exchangeSized(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) {
    exchange(send, recv);
}
double commSeconds() { return 0; }

} // namespace Pstream
} // namespace sgf
