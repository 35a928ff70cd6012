// Writes the synthetic cases that tests/interop/*.sh open with ParaView and
// foamToVTK. With SGF_WRITE_TEST_CASE=<dir> the cases stay in <dir>:
//   <dir>/ascii, <dir>/binary   OpenFOAM cases (mesh, system, case.foam,
//                               times 0 0.25 0.5 1, clouds soil + boulders)
//   <dir>/hdf5/run.h5 + run.xmf the same clouds in HDF5/XDMF3
//   <dir>/expected.json         counts, field kinds and sample values
// Without it the test writes to a temp dir, checks the files and removes them.
#include "core/time/TimeFolders.H"
#include "io/FoamCloudIO.H"
#include "io/FoamFile.H"
#include "io/Hdf5CloudIO.H"
#include "CloudIOTestUtil.H"

#include <gtest/gtest.h>

#include <cstdlib>
#include <memory>

using namespace sgf;
namespace fs = std::filesystem;

namespace {

struct TimeSpec {
    const char* name;
    double value;
};
const TimeSpec kTimes[] = {{"0", 0}, {"0.25", 0.25}, {"0.5", 0.5}, {"1", 1}};

CloudData soil(int k, double t) {
    CloudData c;
    c.name = "soil";
    const int n = 100 + 3 * k;
    std::vector<long> mat, id;
    std::vector<double> rho, eps;
    std::vector<Vec3> U, disp;
    std::vector<SymmTensor> sig;
    for (int i = 0; i < n; ++i) {
        c.positions.emplace_back(0.01 * i + 0.1 * t, 0.02 * (i % 10), 0.005 * (i % 7));
        U.emplace_back(i + t, -0.5 * i, 0.25 * i * t);
        sig.emplace_back(-1000 - i, 10 + i, 20 + i, -2000 - i, 30 + i, -3000 - i - t);
        rho.push_back(2000 + 0.5 * i + t);
        eps.push_back(1e-4 * i * t);
        mat.push_back(i % 3);
        id.push_back(i + 1);
        disp.emplace_back(0.1 * t, 1e-3 * i * t, 0);
    }
    c.labelFields = {{"material", mat}, {"origId", id}};
    c.scalarFields = {{"rho", rho}, {"epsilonP", eps}};
    c.vectorFields = {{"U", U}, {"displacement", disp}};
    c.symmTensorFields = {{"sigma", sig}};
    return c;
}

CloudData boulders(double t) {
    CloudData c;
    c.name = "boulders";
    std::vector<long> id;
    std::vector<double> d;
    std::vector<Vec3> U;
    for (int j = 0; j < 5; ++j) {
        c.positions.emplace_back(0.2 * j, 0.5, 0.01);
        id.push_back(j);
        d.push_back(0.1 + 0.01 * j);
        U.emplace_back(0, 0, -t * j);
    }
    c.labelFields = {{"origId", id}};
    c.scalarFields = {{"d", d}};
    c.vectorFields = {{"U", U}};
    return c;
}

std::string num(double v) {
    std::string s;
    appendScalar(s, v, 17);
    return s;
}

std::string sampleJson(const CloudData& c, std::size_t i) {
    std::string s =
        "{\"positions\": [" + num(c.positions[i].x) + ", " + num(c.positions[i].y) + ", " + num(c.positions[i].z) + "]";
    for (const auto& [n, v] : c.labelFields) s += ", \"" + n + "\": [" + std::to_string(v[i]) + "]";
    for (const auto& [n, v] : c.scalarFields) s += ", \"" + n + "\": [" + num(v[i]) + "]";
    for (const auto& [n, v] : c.vectorFields)
        s += ", \"" + n + "\": [" + num(v[i].x) + ", " + num(v[i].y) + ", " + num(v[i].z) + "]";
    for (const auto& [n, v] : c.symmTensorFields) {
        const SymmTensor& x = v[i];
        s += ", \"" + n + "\": [" + num(x.xx) + ", " + num(x.xy) + ", " + num(x.xz) + ", " + num(x.yy) + ", " +
            num(x.yz) + ", " + num(x.zz) + "]";
    }
    return s + "}";
}

std::string kindsJson(const CloudData& c) {
    std::string s = "{";
    auto add = [&](const std::string& n, const char* k) {
        s += (s.size() > 1 ? ", \"" : "\"") + n + "\": \"" + k + "\"";
    };
    for (const auto& f : c.labelFields) add(f.first, "label");
    for (const auto& f : c.scalarFields) add(f.first, "scalar");
    for (const auto& f : c.vectorFields) add(f.first, "vector");
    for (const auto& f : c.symmTensorFields) add(f.first, "symmTensor");
    return s + "}";
}

void writeControlDict(const fs::path& caseDir, bool binary) {
    writeFileAtomic(caseDir / "system/controlDict",
                    foamFileHeader("dictionary", "system", "controlDict") +
                        "application     sphGeoFoam;\nstartFrom       startTime;\nstartTime       0;\n"
                        "stopAt          endTime;\nendTime         1;\ndeltaT          0.25;\n"
                        "writeControl    timeStep;\nwriteInterval   1;\npurgeWrite      0;\n"
                        "writeFormat     " +
                        std::string(binary ? "binary" : "ascii") +
                        ";\n"
                        "writePrecision  8;\nwriteCompression off;\ntimeFormat      general;\n"
                        "timePrecision   6;\nrunTimeModifiable false;\n" +
                        foamFileFooter());
}

void writeCases(const fs::path& root) {
    std::vector<CloudData> all;
    for (int k = 0; k < 4; ++k) {
        all.push_back(soil(k, kTimes[k].value));
        all.push_back(boulders(kTimes[k].value));
    }
    std::vector<const CloudData*> ptrs;
    for (const CloudData& c : all) ptrs.push_back(&c);
    const auto [lo, hi] = paddedBoundingBox(ptrs, 0.05);

    for (bool binary : {false, true}) {
        const fs::path caseDir = root / (binary ? "binary" : "ascii");
        fs::remove_all(caseDir);
        writeControlDict(caseDir, binary);
        writeFoamSystemStubs(caseDir);
        writeBoundingMesh(caseDir, lo, hi);
        writeCaseFoam(caseDir);
        for (int k = 0; k < 4; ++k) {
            TimeFolderTransaction tx(caseDir, kTimes[k].name);
            for (int c = 0; c < 2; ++c) writeFoamCloud(tx.dir(), all[2 * k + c], {binary, 8});
            tx.commit();
        }
    }

    fs::remove_all(root / "hdf5");
    Hdf5CloudWriter w(root / "hdf5/run.h5", false);
    for (int k = 0; k < 4; ++k) w.write(kTimes[k].value, kTimes[k].name, {&all[2 * k], &all[2 * k + 1]});

    std::string j = "{\n  \"cases\": [\"ascii\", \"binary\"],\n  \"xdmf\": \"hdf5/run.xmf\",\n  \"times\": [";
    for (int k = 0; k < 4; ++k)
        j += std::string(k ? ", " : "") + "{\"name\": \"" + kTimes[k].name + "\", \"value\": " + num(kTimes[k].value) +
            "}";
    j += "],\n  \"clouds\": {";
    for (int c = 0; c < 2; ++c) {
        j += std::string(c ? "," : "") + "\n    \"" + all[c].name + "\": {\"fields\": " + kindsJson(all[c]) +
            ", \"times\": {";
        for (int k = 0; k < 4; ++k) {
            const CloudData& cd = all[2 * k + c];
            const std::size_t n = cd.size();
            j += std::string(k ? ", " : "") + "\n      \"" + kTimes[k].name + "\": {\"n\": " + std::to_string(n) +
                ", \"samples\": {";
            const std::size_t idx[] = {0, 3, n - 1};
            for (int s = 0; s < 3; ++s)
                j += std::string(s ? ", " : "") + "\"" + std::to_string(idx[s]) + "\": " + sampleJson(cd, idx[s]);
            j += "}}";
        }
        j += "}}";
    }
    j += "\n  }\n}\n";
    writeFileAtomic(root / "expected.json", j);
}

} // namespace

TEST(CloudIOInterop, WriteSyntheticCase) {
    const char* env = std::getenv("SGF_WRITE_TEST_CASE");
    std::unique_ptr<test::TempDir> tmp;
    fs::path root;
    if (env && *env) {
        root = env;
        fs::create_directories(root);
    } else {
        tmp = std::make_unique<test::TempDir>("interop");
        root = tmp->path();
    }
    writeCases(root);

    for (const char* cs : {"ascii", "binary"}) {
        const fs::path caseDir = root / cs;
        for (const char* f : {"case.foam", "system/controlDict", "system/fvSchemes", "system/fvSolution",
                              "constant/polyMesh/points", "constant/polyMesh/boundary"})
            EXPECT_TRUE(fs::exists(caseDir / f)) << caseDir / f;
        const auto times = listTimeFolders(caseDir);
        ASSERT_EQ(times.size(), 4u) << caseDir;
        for (int k = 0; k < 4; ++k) {
            EXPECT_EQ(times[k].second, kTimes[k].name);
            EXPECT_TRUE(fs::exists(caseDir / kTimes[k].name / "uniform/lagrangian/soil/cloudProperties"));
            test::expectSameCloud(soil(k, kTimes[k].value), readFoamCloud(caseDir / kTimes[k].name, "soil"),
                                  std::string(cs) == "binary" ? 0 : 1e-7);
            test::expectSameCloud(boulders(kTimes[k].value), readFoamCloud(caseDir / kTimes[k].name, "boulders"), 1e-7);
        }
    }
    ASSERT_EQ(hdf5ListTimes(root / "hdf5/run.h5").size(), 4u);
    test::expectSameCloud(soil(3, 1), hdf5ReadCloud(root / "hdf5/run.h5", "1", "soil"), 0);
    EXPECT_TRUE(fs::exists(root / "hdf5/run.xmf"));
    EXPECT_TRUE(fs::exists(root / "expected.json"));
}
