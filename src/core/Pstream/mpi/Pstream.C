// The MPI Pstream (Pstream.H), over MPI_COMM_WORLD. OpenMP threads call none of this (funneled).
#include "core/Pstream/Pstream.H"

#include "core/error/Error.H"

#include <mpi.h>

#include <cstdio>
#include <cstdlib>

namespace sgf {
namespace Pstream {

namespace {
bool started = false;
int me = 0, np = 1;
double commTime = 0;
struct Timed {
    double t0 = MPI_Wtime();
    ~Timed() { commTime += MPI_Wtime() - t0; }
};
template <class T> T reduce(T v, MPI_Datatype type, MPI_Op op) {
    if (!started) return v;
    Timed t;
    T r{};
    MPI_Allreduce(&v, &r, 1, type, op, MPI_COMM_WORLD);
    return r;
}
} // namespace

void init(int& argc, char**& argv, bool parallel) {
    if (!parallel) return;
    int provided = 0;
    MPI_Init_thread(&argc, &argv, MPI_THREAD_FUNNELED, &provided);
    started = true;
    MPI_Comm_rank(MPI_COMM_WORLD, &me);
    MPI_Comm_size(MPI_COMM_WORLD, &np);
}
void finalize() {
    if (started) MPI_Finalize();
    started = false;
}
void abort(int code) {
    if (started) MPI_Abort(MPI_COMM_WORLD, code);
    std::exit(code);
}
bool parallel() { return started; }
int rank() { return me; }
int nProcs() { return np; }
bool master() { return me == 0; }
std::string library() {
    char v[MPI_MAX_LIBRARY_VERSION_STRING];
    int n = 0;
    MPI_Get_library_version(v, &n);
    std::string s(v, n > 0 ? n : 0);
    const auto e = s.find_first_of(",\n");
    return e == std::string::npos ? s : s.substr(0, e);
}
double min(double v) { return reduce(v, MPI_DOUBLE, MPI_MIN); }
double max(double v) { return reduce(v, MPI_DOUBLE, MPI_MAX); }
double sum(double v) { return reduce(v, MPI_DOUBLE, MPI_SUM); }
long sum(long v) { return reduce(v, MPI_LONG, MPI_SUM); }
bool any(bool v) { return reduce(v ? 1 : 0, MPI_INT, MPI_MAX) != 0; }
void sum(std::vector<double>& v) {
    if (!started || v.empty()) return;
    Timed t;
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
}
void sum(std::vector<long>& v) {
    if (!started || v.empty()) return;
    Timed t;
    MPI_Allreduce(MPI_IN_PLACE, v.data(), static_cast<int>(v.size()), MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
}
std::vector<double> allGather(const std::vector<double>& v) {
    if (!started) return v;
    Timed t;
    std::vector<double> all(v.size() * np);
    MPI_Allgather(v.data(), static_cast<int>(v.size()), MPI_DOUBLE, all.data(), static_cast<int>(v.size()), MPI_DOUBLE,
                  MPI_COMM_WORLD);
    return all;
}
std::vector<double> allGatherv(const std::vector<double>& v) {
    if (!started) return v;
    Timed t;
    int n = static_cast<int>(v.size());
    std::vector<int> counts(np), displs(np, 0);
    MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, MPI_COMM_WORLD);
    for (int r = 1; r < np; ++r) displs[r] = displs[r - 1] + counts[r - 1];
    std::vector<double> all(displs.back() + counts.back());
    MPI_Allgatherv(v.data(), n, MPI_DOUBLE, all.data(), counts.data(), displs.data(), MPI_DOUBLE, MPI_COMM_WORLD);
    return all;
}
void exchange(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) {
    if (!started) {
        recv.assign(1, send.empty() ? std::vector<char>{} : send[0]);
        return;
    }
    Timed t;
    std::vector<long> sendN(np), recvN(np);
    for (int r = 0; r < np; ++r) sendN[r] = static_cast<long>(send[r].size());
    MPI_Alltoall(sendN.data(), 1, MPI_LONG, recvN.data(), 1, MPI_LONG, MPI_COMM_WORLD);
    recv.assign(np, {});
    std::vector<MPI_Request> req;
    for (int r = 0; r < np; ++r)
        if (recvN[r] > 0) {
            recv[r].resize(recvN[r]);
            req.emplace_back();
            MPI_Irecv(recv[r].data(), static_cast<int>(recvN[r]), MPI_BYTE, r, 7, MPI_COMM_WORLD, &req.back());
        }
    for (int r = 0; r < np; ++r)
        if (sendN[r] > 0) {
            req.emplace_back();
            MPI_Isend(send[r].data(), static_cast<int>(sendN[r]), MPI_BYTE, r, 7, MPI_COMM_WORLD, &req.back());
        }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}
void exchangeSized(const std::vector<std::vector<char>>& send, std::vector<std::vector<char>>& recv) {
    if (!started) {
        recv.assign(1, send.empty() ? std::vector<char>{} : send[0]);
        return;
    }
    Timed t;
    std::vector<MPI_Request> req;
    for (int r = 0; r < np; ++r)
        if (!recv[r].empty()) {
            req.emplace_back();
            MPI_Irecv(recv[r].data(), static_cast<int>(recv[r].size()), MPI_BYTE, r, 8, MPI_COMM_WORLD, &req.back());
        }
    for (int r = 0; r < np; ++r)
        if (!send[r].empty()) {
            req.emplace_back();
            MPI_Isend(send[r].data(), static_cast<int>(send[r].size()), MPI_BYTE, r, 8, MPI_COMM_WORLD, &req.back());
        }
    MPI_Waitall(static_cast<int>(req.size()), req.data(), MPI_STATUSES_IGNORE);
}
double commSeconds() { return commTime; }

} // namespace Pstream
} // namespace sgf
