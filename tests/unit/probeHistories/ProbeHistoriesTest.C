// Unit tests of postProcessing/ProbeHistories: followed particles, point
// interpolation, acceleration, time selection, HDF5 input.
#include "ProbeHistoriesTestUtil.H"

#include <cmath>

using namespace sgf;
using namespace sgf::probeTest;

namespace {

const Vec3 V{0.3, -0.2, 0.0}; // constant velocity
const Vec3 A{1.5, -9.81, 0.0}; // constant acceleration
const Vec3 U0{0.1, 0.4, 0.0};

/// Ten particles on a line moving with velocity V (U and displacement exact).
CloudData movingLine(double t) {
    CloudData c = soilCloud(10);
    auto& U = field(c.vectorFields, "U");
    auto& D = field(c.vectorFields, "displacement");
    for (std::size_t i = 0; i < 10; ++i) {
        const Vec3 d = t * V;
        c.positions[i] = Vec3{0.01 * i, 0.0, 0.0} + d;
        U[i] = V;
        D[i] = d;
    }
    return c;
}

/// Particles accelerating uniformly: U = U0 + A t.
CloudData accelerating(double t) {
    CloudData c = soilCloud(5);
    auto& U = field(c.vectorFields, "U");
    for (std::size_t i = 0; i < 5; ++i) {
        c.positions[i] = Vec3{0.01 * i, 0, 0} + t * U0 + (0.5 * t * t) * A;
        U[i] = U0 + t * A;
    }
    return c;
}

bool sameValue(double a, double b) { return a == b || (std::isnan(a) && std::isnan(b)); }

std::vector<double> tenths(int n) {
    std::vector<double> t;
    for (int k = 0; k < n; ++k) t.push_back(k / 10.0);
    return t;
}

const char* lineDict = R"(
fields (U displacement U_x displacement_y);
probes
{
    third { type particle; location (0.0301 0.001 0); }
}
)";

} // namespace

TEST(ProbeHistoriesParticle, ConstantVelocityExactAsciiAndBinary) {
    for (Format fmt : {Format::ascii, Format::binary}) {
        TempCase c(fmt == Format::ascii ? "velA" : "velB");
        const auto times = tenths(6);
        writeCase(c.path(), times, movingLine, fmt);
        const ProbeHistoriesResult r = run(c.path(), lineDict);
        ASSERT_EQ(r.timeNames.size(), times.size());
        ASSERT_EQ(r.followedIds.size(), 1u);
        EXPECT_EQ(r.followedIds[0], 3);
        const auto& U = historyOf(r, "U");
        const auto& D = historyOf(r, "displacement");
        EXPECT_EQ(U.nComponents, 3);
        for (std::size_t k = 0; k < times.size(); ++k) {
            const Vec3 d = times[k] * V;
            EXPECT_EQ(U.values[k][0][0], V.x);
            EXPECT_EQ(U.values[k][0][1], V.y);
            EXPECT_EQ(U.values[k][0][2], V.z);
            EXPECT_EQ(D.values[k][0][0], d.x) << k;
            EXPECT_EQ(D.values[k][0][1], d.y) << k;
            EXPECT_EQ(historyOf(r, "U_x").values[k][0][0], V.x);
            EXPECT_EQ(historyOf(r, "displacement_y").values[k][0][0], d.y);
            EXPECT_EQ(historyOf(r, "U_x").nComponents, 1);
        }
        EXPECT_TRUE(r.warnings.empty());
        EXPECT_EQ(r.outputDir, c.path() / "postProcessing" / "probeHistories" / "0");
        EXPECT_TRUE(fs::exists(r.outputDir / "U"));
        EXPECT_TRUE(fs::exists(r.outputDir / "displacement_y"));
    }
}

TEST(ProbeHistoriesParticle, ConstantAccelerationUniformSpacing) {
    TempCase c("acc");
    writeCase(c.path(), tenths(6), accelerating, Format::binary);
    const auto r = run(c.path(),
                       "fields (acceleration acceleration_y U);\n"
                       "probes { a { type particle; location (0.02 0 0); } }\n");
    const auto& a = historyOf(r, "acceleration");
    ASSERT_EQ(a.values.size(), 6u);
    for (std::size_t k = 0; k < a.values.size(); ++k) { // ends one-sided, interior central
        EXPECT_NEAR(a.values[k][0][0], A.x, 1e-9) << k;
        EXPECT_NEAR(a.values[k][0][1], A.y, 1e-9) << k;
        EXPECT_NEAR(a.values[k][0][2], 0.0, 1e-9) << k;
        EXPECT_NEAR(historyOf(r, "acceleration_y").values[k][0][0], A.y, 1e-9);
    }
}

TEST(ProbeHistoriesParticle, AccelerationCentralOnNonUniformTimes) {
    // U = U0 + A t + J t^2/2: the 3-point non-uniform difference is exact for it
    const Vec3 J{4.0, 2.0, 0.0};
    auto make = [&](double t) {
        CloudData c = soilCloud(2);
        auto& U = field(c.vectorFields, "U");
        for (std::size_t i = 0; i < 2; ++i) {
            c.positions[i] = Vec3{0.01 * i, 0, 0};
            U[i] = U0 + t * A + (0.5 * t * t) * J;
        }
        return c;
    };
    TempCase c("accNU");
    const std::vector<double> times{0, 0.1, 0.25, 0.3, 0.5};
    writeCase(c.path(), times, make, Format::ascii);
    const auto r = run(c.path(), "fields (acceleration); probes { a { type particle; location (0 0 0); } }");
    const auto& a = historyOf(r, "acceleration");
    for (std::size_t k = 1; k + 1 < times.size(); ++k) {
        EXPECT_NEAR(a.values[k][0][0], A.x + times[k] * J.x, 1e-9) << k;
        EXPECT_NEAR(a.values[k][0][1], A.y + times[k] * J.y, 1e-9) << k;
    }
    // one-sided at the ends: the mean over the first/last interval
    EXPECT_NEAR(a.values[0][0][0], A.x + 0.05 * J.x, 1e-9);
    EXPECT_NEAR(a.values[4][0][0], A.x + 0.4 * J.x, 1e-9);
}

TEST(ProbeHistoriesParticle, FollowedByIdAfterReorderAndVanished) {
    // the particles are written in a different order at every time; particle 7 leaves at t = 0.3
    auto make = [](double t) {
        const int k = static_cast<int>(std::lround(t * 10));
        CloudData c;
        c.name = "soil";
        std::vector<long> ids;
        std::vector<double> eps;
        std::vector<Vec3> U;
        for (int n = 0; n < 10; ++n) {
            const int id = (n * 3 + k * 7) % 10; // a permutation, different for every k
            if (id == 7 && k >= 3) continue;
            ids.push_back(id);
            c.positions.push_back(Vec3{0.01 * id, 0.001 * k, 0});
            eps.push_back(100.0 * id + k);
            U.push_back(Vec3{double(id), double(k), 0});
        }
        c.labelFields = {{"origId", ids}};
        c.scalarFields = {{"epsilonP", eps}};
        c.vectorFields = {{"U", U}};
        return c;
    };
    TempCase c("reorder");
    writeCase(c.path(), tenths(5), make, Format::binary);
    const auto r = run(c.path(), R"(fields (epsilonP U origId);
probes
{
    four  { type particle; location (0.0399 0 0); }
    seven { type particle; origId 7; }
}
)");
    EXPECT_EQ(r.followedIds, (std::vector<long>{4, 7}));
    const auto& e = historyOf(r, "epsilonP");
    for (int k = 0; k < 5; ++k) {
        EXPECT_EQ(e.values[k][0][0], 400.0 + k) << k;
        EXPECT_EQ(historyOf(r, "U").values[k][0][0], 4.0);
        EXPECT_EQ(historyOf(r, "origId").values[k][0][0], 4.0);
        if (k < 3)
            EXPECT_EQ(e.values[k][1][0], 700.0 + k) << k;
        else
            EXPECT_TRUE(std::isnan(e.values[k][1][0])) << k;
    }
    ASSERT_EQ(r.warnings.size(), 1u); // warned once, not at every time
    EXPECT_NE(r.warnings[0].find("origId 7"), std::string::npos) << r.warnings[0];
    EXPECT_NE(r.warnings[0].find("0.3"), std::string::npos) << r.warnings[0];
    const std::string text = readText(r.outputDir / "epsilonP");
    EXPECT_NE(text.find("nan"), std::string::npos);
    EXPECT_NE(readText(r.outputDir / "origId").find(" 4 "), std::string::npos); // labels as integers
}

TEST(ProbeHistoriesPoint, LinearFieldOnSymmetricLattice) {
    for (int dim : {2, 3}) {
        const double dx = 0.01;
        const int n = dim == 2 ? 21 : 11;
        auto f = [](const Vec3& x) { return 2.0 + 3.0 * x.x - 5.0 * x.y + 7.0 * x.z; };
        auto make = [&](double t) {
            CloudData c;
            c.name = "soil";
            std::vector<long> ids, mat;
            std::vector<double> eps, mass, rho;
            std::vector<Vec3> U;
            std::vector<SymmTensor> sig;
            long id = 0;
            for (int i = 0; i < n; ++i)
                for (int j = 0; j < n; ++j)
                    for (int k = 0; k < (dim == 3 ? n : 1); ++k) {
                        const Vec3 x{i * dx, j * dx, k * dx};
                        c.positions.push_back(x);
                        ids.push_back(id++);
                        mat.push_back(i % 2);
                        eps.push_back(f(x) * (1 + t));
                        mass.push_back(0.2);
                        rho.push_back(2000);
                        U.push_back(Vec3{x.x, f(x), -x.y});
                        sig.push_back(SymmTensor{-f(x), x.x, 0, -2 * f(x), x.y, -3 * f(x)});
                    }
            c.labelFields = {{"material", mat}, {"origId", ids}};
            c.scalarFields = {{"epsilonP", eps}, {"mass", mass}, {"rho", rho}};
            c.vectorFields = {{"U", U}};
            c.symmTensorFields = {{"sigma", sig}};
            return c;
        };
        TempCase c("lattice");
        writeCase(c.path(), {0, 0.5}, make, Format::binary, dx, dim);
        const double mid = (n / 2) * dx;
        const Vec3 node{mid, mid, dim == 3 ? mid : 0.0};
        const Vec3 centre{mid + dx / 2, mid + dx / 2, dim == 3 ? mid + dx / 2 : 0.0};
        // beyond the support (2.4 dx) of the lattice's last column, within maxDistance (3 dx): nan
        const Vec3 outside{(n - 1) * dx + 2.7 * dx, mid, dim == 3 ? mid : 0.0};
        std::ostringstream d;
        d.precision(17);
        d << "fields (epsilonP U sigma p U_y material);\nprobes\n{\n"
          << "    node   { type point; location (" << node.x << ' ' << node.y << ' ' << node.z << "); }\n"
          << "    centre { type point; location (" << centre.x << ' ' << centre.y << ' ' << centre.z
          << "); smoothingLengthRatio 1.5; }\n"
          << "    outside { type point; location (" << outside.x << ' ' << outside.y << ' ' << outside.z << "); }\n}\n";
        const auto r = run(c.path(), d.str());
        const auto& e = historyOf(r, "epsilonP");
        for (int k = 0; k < 2; ++k) {
            const double s = 1 + 0.5 * k;
            int p = 0;
            for (const Vec3& x : {node, centre}) {
                EXPECT_NEAR(e.values[k][p][0], f(x) * s, 1e-10 * std::abs(f(x) * s)) << dim << " " << p;
                const auto& u = historyOf(r, "U").values[k][p];
                EXPECT_NEAR(u[0], x.x, 1e-10 * x.x);
                EXPECT_NEAR(u[1], f(x), 1e-10 * std::abs(f(x)));
                EXPECT_NEAR(u[2], -x.y, 1e-10 * x.y);
                EXPECT_NEAR(historyOf(r, "U_y").values[k][p][0], f(x), 1e-10 * std::abs(f(x)));
                const auto& sg = historyOf(r, "sigma").values[k][p];
                EXPECT_NEAR(sg[3], -2 * f(x), 1e-10 * std::abs(2 * f(x)));
                EXPECT_NEAR(sg[4], x.y, 1e-10 * x.y);
                EXPECT_NEAR(historyOf(r, "p").values[k][p][0], 2 * f(x), 1e-10 * std::abs(2 * f(x)));
                const double m = historyOf(r, "material").values[k][p][0];
                EXPECT_TRUE(m == 0 || m == 1) << m;
                ++p;
            }
            EXPECT_TRUE(std::isnan(e.values[k][2][0]));
            EXPECT_TRUE(std::isnan(historyOf(r, "U").values[k][2][1]));
        }
        EXPECT_NE(readText(r.outputDir / "U").find("(nan nan nan)"), std::string::npos);
        ASSERT_EQ(r.warnings.size(), 1u);
        EXPECT_NE(r.warnings[0].find("point probe 'outside': no particle came inside its support"), std::string::npos)
            << r.warnings[0];
    }
}

TEST(ProbeHistoriesTime, SelectionAndLatestTime) {
    TempCase c("select");
    writeCase(c.path(), tenths(6), accelerating, Format::ascii);
    // by origId: a location would be looked for at the first selected time, where the particles have moved
    const std::string dict = "fields (U acceleration); probes { a { type particle; origId 0; } }";
    const auto all = run(c.path(), dict);
    const auto part = run(c.path(), dict, "0.1:0.3");
    EXPECT_EQ(part.timeNames, (std::vector<std::string>{"0.1", "0.2", "0.3"}));
    EXPECT_EQ(part.outputDir, c.path() / "postProcessing" / "probeHistories" / "0.1");
    for (std::size_t k = 0; k < 3; ++k) // neighbours outside the selection are still used
        for (int m = 0; m < 3; ++m) {
            EXPECT_EQ(historyOf(part, "acceleration").values[k][0][m],
                      historyOf(all, "acceleration").values[k + 1][0][m]);
            EXPECT_EQ(historyOf(part, "U").values[k][0][m], historyOf(all, "U").values[k + 1][0][m]);
        }
    EXPECT_EQ(run(c.path(), dict, "0.2,0.5").timeNames, (std::vector<std::string>{"0.2", "0.5"}));
    const auto last = run(c.path(), dict, "", true);
    EXPECT_EQ(last.timeNames, (std::vector<std::string>{"0.5"}));
    EXPECT_NEAR(historyOf(last, "acceleration").values[0][0][1], A.y, 1e-9);
    EXPECT_EQ(run(c.path(), dict, ":0.25", true).timeNames, (std::vector<std::string>{"0.2"}));
    const std::string err = errorOf([&] { run(c.path(), dict, "7:8"); });
    EXPECT_NE(err.find("no time selected"), std::string::npos) << err;
    EXPECT_NE(err.find("0 0.1 0.2 0.3 0.4 0.5"), std::string::npos) << err;
}

TEST(ProbeHistoriesHdf5, ReadsTheRunFileWithoutFoamFiles) {
    const std::string dict = "fields (U displacement); probes { p { type particle; location (0.0301 0 0); }"
                             " q { type point; location (0.045 0 0); } }";
    TempCase foam("h5ref");
    writeCase(foam.path(), tenths(4), movingLine, Format::binary);
    const auto ref = run(foam.path(), dict);
    TempCase c("h5");
    writeCase(c.path(), tenths(4), movingLine, Format::hdf5);
    ASSERT_TRUE(fs::exists(c / (c.path().filename().string() + ".h5")));
    ASSERT_FALSE(fs::exists(c / "0.1/lagrangian"));
    const auto r = run(c.path(), dict);
    EXPECT_EQ(r.timeNames, (std::vector<std::string>{"0", "0.1", "0.2", "0.3"}));
    for (const char* f : {"U", "displacement"})
        for (std::size_t k = 0; k < 4; ++k)
            for (int p = 0; p < 2; ++p)
                for (int m = 0; m < 3; ++m)
                    EXPECT_TRUE(sameValue(historyOf(r, f).values[k][p][m], historyOf(ref, f).values[k][p][m]));
    EXPECT_EQ(readText(r.outputDir / "U"), readText(ref.outputDir / "U"));
    // the time folders may go too: times and clouds come from the HDF5 file
    for (const char* t : {"0", "0.1", "0.2", "0.3"}) fs::remove_all(c / t);
    const auto noFolders = run(c.path(), dict + " particleSpacing 0.01;");
    EXPECT_EQ(noFolders.timeNames, r.timeNames);
    EXPECT_EQ(historyOf(noFolders, "displacement").values[3][0][0], historyOf(r, "displacement").values[3][0][0]);
}
