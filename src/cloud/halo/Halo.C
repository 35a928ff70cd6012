#include "cloud/halo/Halo.H"

#include "core/error/Error.H"
#include "core/Pstream/Pstream.H"

#include <algorithm>
#include <cmath>
#include <cstring>

namespace sgf {

namespace {

template <class T> void put(std::vector<char>& b, const T& v) {
    const std::size_t n = b.size();
    b.resize(n + sizeof(T));
    std::memcpy(b.data() + n, &v, sizeof(T));
}
template <class T> T take(const std::vector<char>& b, std::size_t& at) {
    T v;
    std::memcpy(&v, b.data() + at, sizeof(T));
    at += sizeof(T);
    return v;
}

/// What a halo copy needs at every evaluation (the packed record is made from it as for soil).
struct State {
    Vec3 x, v, dvdt, spin;
    double rho, drhodt;
    SymmTensor sigma, strainRate;
};
State stateOf(const ParticleFields& f, std::size_t i) {
    return {f.x[i], f.v[i], f.dvdt[i], f.spin[i], f.rho[i], f.drhodt[i], f.sigma[i], f.strainRate[i]};
}
void setState(ParticleFields& f, std::size_t i, const State& s) {
    f.x[i] = s.x;
    f.v[i] = s.v;
    f.dvdt[i] = s.dvdt;
    f.spin[i] = s.spin;
    f.rho[i] = s.rho;
    f.drhodt[i] = s.drhodt;
    f.sigma[i] = s.sigma;
    f.strainRate[i] = s.strainRate;
}

/// Squared distance from x to the box [lo, hi] (0 inside).
double distance2(const Vec3& x, const double* lo, const double* hi) {
    double d2 = 0;
    for (int k = 0; k < 3; ++k) {
        const double d = x[k] < lo[k] ? lo[k] - x[k] : (x[k] > hi[k] ? x[k] - hi[k] : 0.0);
        d2 += d * d;
    }
    return d2;
}

} // namespace

long Halo::migrate(ParticleFields& f, const Partition& p) {
    f.resize(f.haloBegin());
    f.nHalo = 0;
    const int np = Pstream::nProcs(), me = Pstream::rank();
    std::vector<std::vector<char>> send(np), recv;
    std::vector<char> stays(f.nSoil, 1);
    long sent = 0;
    for (std::size_t i = 0; i < f.nSoil; ++i) {
        const int o = p.owner(f.x[i]);
        if (o == me) continue;
        if (o < 0 || o >= np) throw RunError("particle " + std::to_string(f.origId[i]) + " has no owner");
        stays[i] = 0;
        ++sent;
        std::vector<char>& b = send[o];
        put(b, stateOf(f, i));
        put(b, f.x0[i]);
        put(b, f.m[i]);
        put(b, f.material[i]);
        put(b, f.origId[i]);
        for (const auto& kv : f.scalarState) put(b, kv.second[i]);
        for (const auto& kv : f.tensorState) put(b, kv.second[i]);
    }
    Pstream::exchange(send, recv);
    // the new soil: the particles that stay (in order), then the arrivals, then the walls
    ParticleFields g;
    g.scalarState = f.scalarState;
    g.tensorState = f.tensorState;
    for (auto& kv : g.scalarState) kv.second.clear();
    for (auto& kv : g.tensorState) kv.second.clear();
    auto copy = [&](std::size_t i) {
        const std::size_t k = g.append(f.x[i], f.m[i], f.rho[i], f.material[i], f.origId[i]);
        setState(g, k, stateOf(f, i));
        g.x0[k] = f.x0[i];
        if (i < f.nSoil) {
            for (auto& kv : g.scalarState) kv.second.push_back(f.scalarState.at(kv.first)[i]);
            for (auto& kv : g.tensorState) kv.second.push_back(f.tensorState.at(kv.first)[i]);
        }
    };
    for (std::size_t i = 0; i < f.nSoil; ++i)
        if (stays[i]) copy(i);
    for (int r = 0; r < np; ++r) {
        const std::vector<char>& b = recv[r];
        std::size_t at = 0;
        while (at < b.size()) {
            const State s = take<State>(b, at);
            const Vec3 x0 = take<Vec3>(b, at);
            const double m = take<double>(b, at);
            const int mat = take<int>(b, at);
            const long id = take<long>(b, at);
            const std::size_t k = g.append(s.x, m, s.rho, mat, id);
            setState(g, k, s);
            g.x0[k] = x0;
            for (auto& kv : g.scalarState) kv.second.push_back(take<double>(b, at));
            for (auto& kv : g.tensorState) kv.second.push_back(take<SymmTensor>(b, at));
        }
    }
    g.nSoil = g.size();
    for (std::size_t i = f.nSoil; i < f.nSoil + f.nWall; ++i) copy(i);
    g.nWall = g.size() - g.nSoil;
    f = std::move(g);
    return sent;
}

void Halo::build(ParticleFields& f, double reach) {
    f.resize(f.haloBegin());
    f.nHalo = 0;
    const int np = Pstream::nProcs(), me = Pstream::rank();
    // every process's soil box (an empty one: lo > hi, which no point is near)
    std::vector<double> box{HUGE_VAL, HUGE_VAL, HUGE_VAL, -HUGE_VAL, -HUGE_VAL, -HUGE_VAL};
    for (std::size_t i = 0; i < f.nSoil; ++i)
        for (int k = 0; k < 3; ++k) {
            box[k] = std::min(box[k], f.x[i][k]);
            box[3 + k] = std::max(box[3 + k], f.x[i][k]);
        }
    const std::vector<double> boxes = Pstream::allGather(box);
    send_.assign(np, {});
    const double r2 = reach * reach;
    for (int r = 0; r < np; ++r) {
        if (r == me || boxes[6 * r] > boxes[6 * r + 3]) continue;
        for (std::size_t i = 0; i < f.nSoil; ++i)
            if (distance2(f.x[i], &boxes[6 * r], &boxes[6 * r + 3]) <= r2) send_[r].push_back(static_cast<int>(i));
    }
    std::vector<std::vector<char>> out(np), in;
    for (int r = 0; r < np; ++r)
        for (int i : send_[r]) {
            put(out[r], stateOf(f, i));
            put(out[r], f.m[i]);
            put(out[r], f.material[i]);
            put(out[r], f.origId[i]);
        }
    Pstream::exchange(out, in);
    recvBegin_.assign(np, 0);
    recvCount_.assign(np, 0);
    for (int r = 0; r < np; ++r) {
        recvBegin_[r] = f.size();
        std::size_t at = 0;
        while (at < in[r].size()) {
            const State s = take<State>(in[r], at);
            const double m = take<double>(in[r], at);
            const int mat = take<int>(in[r], at);
            const long id = take<long>(in[r], at);
            const std::size_t k = f.append(s.x, m, s.rho, mat, id);
            setState(f, k, s);
            f.x0[k] = s.x;
            ++recvCount_[r];
        }
    }
    f.nHalo = f.size() - f.haloBegin();
    nReceived_ = f.nHalo;
}

void Halo::refresh(ParticleFields& f) const {
    if (!Pstream::parallel()) return;
    const int np = Pstream::nProcs();
    std::vector<std::vector<char>> out(np), in;
    for (int r = 0; r < np; ++r) {
        out[r].reserve(send_[r].size() * sizeof(State));
        for (int i : send_[r]) put(out[r], stateOf(f, i));
    }
    in.assign(np, {});
    for (int r = 0; r < np; ++r) in[r].resize(recvCount_[r] * sizeof(State)); // (the counts of the build)
    Pstream::exchangeSized(out, in);
    for (int r = 0; r < np; ++r) {
        std::size_t at = 0;
        for (std::size_t k = 0; k < recvCount_[r]; ++k) setState(f, recvBegin_[r] + k, take<State>(in[r], at));
    }
}

template <class T> void Halo::refreshField(const ParticleFields& f, std::vector<T>& v) const {
    if (!Pstream::parallel()) return;
    const int np = Pstream::nProcs();
    std::vector<std::vector<char>> out(np), in;
    for (int r = 0; r < np; ++r)
        for (int i : send_[r]) put(out[r], v[i]);
    in.assign(np, {});
    for (int r = 0; r < np; ++r) in[r].resize(recvCount_[r] * sizeof(T));
    Pstream::exchangeSized(out, in);
    if (v.size() < f.imagesBegin()) v.resize(f.imagesBegin());
    for (int r = 0; r < np; ++r) {
        std::size_t at = 0;
        for (std::size_t k = 0; k < recvCount_[r]; ++k) v[recvBegin_[r] + k] = take<T>(in[r], at);
    }
}
template void Halo::refreshField(const ParticleFields&, std::vector<double>&) const;
template void Halo::refreshField(const ParticleFields&, std::vector<SymmTensor>&) const;

} // namespace sgf
