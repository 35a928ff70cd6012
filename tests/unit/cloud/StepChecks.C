// What the leap-frog step gathers on its way through the particles (SphCloud::StepChecks): the
// stable step's maxima, the neighbour-rebuild check and the walls' packed records, which are
// kept while the walls rest. A cloud that takes them must run exactly as one that is made to
// do every pass anew each step (fields() drops what was gathered). And the chunk claims of the
// pair loop (RangeClaims.H) must do every particle once, whoever takes it.
#include "LatticeCloud.H"
#include "particles/RangeClaims.H"
#include "cloud/SphCloud.H"

#include <atomic>
#include <chrono>
#include <gtest/gtest.h>
#include <omp.h>
#include <thread>
#include <utility>

using namespace sgf;

namespace {
const std::string rising = "velocity table ((0 (0 0 0)) (0.01 (0 0 0)) (0.02 (0 0.5 0)));"; // from t = 0.01 s on
const std::string steady = "velocity (0 0.3 0);"; // (not time-dependent: moved by the drift alone)

/// A sheared elastic block over a ghost floor that rises.
SphCloud shearedBlockOnAPiston(const std::string& extra, const std::string& motion) {
    const double dx = 0.01;
    auto lat = test::lattice2D(
        20, 10, dx, 1000.0,
        [](const Vec3& x) {
            return Vec3{20.0 * (x.y - 0.05), 0, 0};
        },
        Vec3{0, dx, 0});
    lat.geom.wallNames = {"piston"};
    CloudData walls;
    walls.name = "walls";
    std::vector<long> id;
    std::vector<double> m, d;
    std::vector<Vec3> n;
    for (int layer = 0; layer < 3; ++layer)
        for (int i = -3; i < 23; ++i) {
            walls.positions.push_back({(i + 0.5) * dx, (0.5 - layer) * dx, 0});
            id.push_back(0);
            m.push_back(1000 * dx * dx);
            d.push_back((layer + 0.5) * dx);
            n.push_back({0, 1, 0});
        }
    walls.labelFields = {{"wallId", id}};
    walls.scalarFields = {{"mass", m}, {"wallDistance", d}};
    walls.vectorFields = {{"wallNormal", n}};
    const auto props = Dictionary::fromString(
        test::elasticProps("boundaries { piston { type ghostParticles; " + motion + " } }\n" + extra));
    return SphCloud("soil", props, lat.geom, lat.soil, &walls);
}

void expectSameRun(const std::string& extra, const std::string& motion = rising) {
    SphCloud gathered = shearedBlockOnAPiston(extra, motion), fresh = shearedBlockOnAPiston(extra, motion);
    double t = 0;
    std::string la, lb;
    for (int s = 0; t < 0.03 && s < 2000; ++s) {
        fresh.fields(); // drops what the last step gathered: every pass is made anew
        const double dtA = gathered.stableDeltaT(0.3, la), dtB = fresh.stableDeltaT(0.3, lb);
        ASSERT_EQ(dtA, dtB) << "step " << s;
        ASSERT_EQ(la, lb);
        gathered.evolve(t, dtA);
        fresh.evolve(t, dtA);
        t += dtA;
    }
    EXPECT_GT(t, 0.02) << "the piston has moved";
    EXPECT_GT(gathered.nNeighbourBuilds(), 3) << "the lists were rebuilt on the way";
    EXPECT_EQ(gathered.nNeighbourBuilds(), fresh.nNeighbourBuilds());
    const ParticleFields& a = gathered.fields();
    const ParticleFields& b = std::as_const(fresh).fields();
    for (std::size_t i = 0; i < a.nSoil + a.nWall; ++i) {
        ASSERT_EQ(a.x[i].x, b.x[i].x) << i;
        ASSERT_EQ(a.x[i].y, b.x[i].y) << i;
        ASSERT_EQ(a.v[i].x, b.v[i].x) << i;
        ASSERT_EQ(a.sigma[i].xy, b.sigma[i].xy) << i;
    }
}
} // namespace

TEST(StepChecks, GatheredChecksGiveTheRunOfFullPasses) { expectSameRun(""); }

TEST(StepChecks, GatheredChecksGiveTheRunOfFullPassesWithASteadyPiston) { expectSameRun("", steady); }

TEST(StepChecks, GatheredChecksGiveTheRunOfFullPassesWithTheFullCorrection) {
    expectSameRun("kernelGradientCorrection full;"); // the signal speed scaled by B^-1, per particle
}

TEST(RangeClaims, EveryParticleOnceWhoeverTakesIt) {
    const std::vector<long> ranges = {0, 1000, 1003, 1003, 5000}; // an empty and a tiny range
    for (int threads : {1, 2, 3}) {
        for (int repeat = 0; repeat < 20; ++repeat) {
            std::vector<std::atomic<int>> hits(5000);
            RangeClaims claims(ranges);
            long total = 0;
#pragma omp parallel num_threads(threads) reduction(+ : total)
            total += claims.run(omp_get_thread_num(), omp_get_num_threads(), [&](long b, long e) {
                for (long i = b; i < e; ++i) hits[i].fetch_add(1);
            });
            EXPECT_EQ(total, 5000);
            for (long i = 0; i < 5000; ++i)
                ASSERT_EQ(hits[i].load(), 1) << "particle " << i << ", " << threads << " threads";
        }
    }
}

TEST(RangeClaims, AFreeThreadTakesOverASlowOnesChunks) {
    if (omp_get_max_threads() < 2) GTEST_SKIP() << "needs 2 threads (OMP_NUM_THREADS)";
    const std::vector<long> ranges = {0, 1000, 2000};
    RangeClaims claims(ranges);
    std::vector<long> done(2, 0), foreign(2, 0);
#pragma omp parallel num_threads(2)
    {
        const int me = omp_get_thread_num();
        done[me] = claims.run(me, 2, [&](long b, long e) {
            if (me == 0) std::this_thread::sleep_for(std::chrono::milliseconds(2)); // a slow thread
            if ((b < 1000) != (me == 0)) foreign[me] += e - b;
        });
    }
    EXPECT_EQ(done[0] + done[1], 2000);
    EXPECT_GT(foreign[1], 0) << "thread 1 should have taken chunks of thread 0's range";
    EXPECT_EQ(foreign[0], 0);
}
