// Dictionary: syntax (entries, sub-dictionaries, comments, lists) and typed access.
#include "DictionaryTestUtil.H"

using sgf::Dictionary;
using sgf::SymmTensor;
using sgf::Token;
using sgf::Vec3;

TEST(DictionaryParse, ScalarsWordsAndSwitches) {
    const auto d = Dictionary::fromString(R"(
        a 1.5;  i -42;  l 123456789012;  e 1e-3;  m -.5;  p +3;
        w MohrCoulomb;  s "two words";  q "say \"hi\"";
        b1 on; b2 off; b3 yes; b4 no; b5 true; b6 false; b7 y; b8 n; b9 1; b10 0;
    )");
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1.5);
    EXPECT_DOUBLE_EQ(d.get<double>("i"), -42);
    EXPECT_EQ(d.get<int>("i"), -42);
    EXPECT_EQ(d.get<long>("l"), 123456789012L);
    EXPECT_DOUBLE_EQ(d.get<double>("e"), 1e-3);
    EXPECT_DOUBLE_EQ(d.get<double>("m"), -0.5);
    EXPECT_EQ(d.get<int>("p"), 3);
    EXPECT_EQ(d.get<std::string>("w"), "MohrCoulomb");
    EXPECT_EQ(d.get<std::string>("s"), "two words");
    EXPECT_EQ(d.get<std::string>("q"), "say \"hi\"");
    for (const char* k : {"b1", "b3", "b5", "b7", "b9"}) EXPECT_TRUE(d.get<bool>(k)) << k;
    for (const char* k : {"b2", "b4", "b6", "b8", "b10"}) EXPECT_FALSE(d.get<bool>(k)) << k;
}

TEST(DictionaryParse, VectorsAndTensors) {
    const auto d = Dictionary::fromString("g (0 0 -9.81);\nsigma (1 2 3 4 5 6);\n");
    const Vec3 g = d.get<Vec3>("g");
    EXPECT_DOUBLE_EQ(g.x, 0);
    EXPECT_DOUBLE_EQ(g.z, -9.81);
    const SymmTensor s = d.get<SymmTensor>("sigma");
    EXPECT_DOUBLE_EQ(s.xx, 1);
    EXPECT_DOUBLE_EQ(s.xy, 2);
    EXPECT_DOUBLE_EQ(s.xz, 3);
    EXPECT_DOUBLE_EQ(s.yy, 4);
    EXPECT_DOUBLE_EQ(s.yz, 5);
    EXPECT_DOUBLE_EQ(s.zz, 6);
}

TEST(DictionaryParse, FoamFileHeaderIsAnOrdinaryEntry) {
    const auto d = Dictionary::fromString(
        "FoamFile\n{\n    version 2.0;\n    format ascii;\n    class dictionary;\n    object x;\n}\na 1;\n");
    ASSERT_TRUE(d.isDict("FoamFile"));
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "x");
    EXPECT_DOUBLE_EQ(d.subDict("FoamFile").get<double>("version"), 2.0);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"FoamFile", "a"}));
}

TEST(DictionaryParse, SubDictionariesScopeAndOrder) {
    const auto d = Dictionary::fromString("soil\n{\n  rho 2000;\n  constitutive { phi 30; c 0; }\n  nu 0.3;\n}\nz 1;\n",
                                          "constant/cloudProperties");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"soil", "z"}));
    const auto& soil = d.subDict("soil");
    EXPECT_EQ(soil.scope(), "soil");
    EXPECT_EQ(soil.keys(), (std::vector<std::string>{"rho", "constitutive", "nu"}));
    EXPECT_EQ(soil.subDict("constitutive").scope(), "soil/constitutive");
    EXPECT_EQ(soil.subDict("constitutive").fileName(), "constant/cloudProperties");
    EXPECT_EQ(soil.pos().line, 1);
    EXPECT_EQ(soil.keyPos("nu").line, 5);
    EXPECT_EQ(soil.keyPos("nu").str(), "constant/cloudProperties:5");
    EXPECT_TRUE(d.found("soil"));
    EXPECT_FALSE(d.found("rho")); // not recursive
    EXPECT_TRUE(d.found("soil/constitutive/phi"));
    EXPECT_DOUBLE_EQ(d.get<double>("soil/constitutive/phi"), 30);
    EXPECT_TRUE(d.isDict("soil"));
    EXPECT_FALSE(d.isDict("z"));
    EXPECT_EQ(d.findDict("z"), nullptr);
    EXPECT_EQ(d.findDict("nope"), nullptr);
    ASSERT_NE(d.findDict("soil"), nullptr);
    const Dictionary empty = d.subOrEmptyDict("water");
    EXPECT_TRUE(empty.keys().empty());
    EXPECT_EQ(empty.scope(), "water");
    EXPECT_DOUBLE_EQ(d.subOrEmptyDict("soil").get<double>("rho"), 2000);
    EXPECT_DOUBLE_EQ(soil.getOrDefault<double>("E", 1e7), 1e7);
    EXPECT_DOUBLE_EQ(soil.getOrDefault<double>("nu", 0.1), 0.3);
}

TEST(DictionaryParse, CommentsAndLineNumbers) {
    const auto d = Dictionary::fromString(
        "// line comment ; { (\n/* block\n   comment } ;\n*/ a 1; // trailing\nb /* inline */ 2;\n"
        "c \"// not a comment\";\n");
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 1);
    EXPECT_EQ(d.keyPos("a").line, 4);
    EXPECT_DOUBLE_EQ(d.get<double>("b"), 2);
    EXPECT_EQ(d.keyPos("b").line, 5);
    EXPECT_EQ(d.get<std::string>("c"), "// not a comment");
}

TEST(DictionaryParse, WordsWithParenthesesAndEmptyValues) {
    const auto d =
        Dictionary::fromString("div(phi,U) Gauss linear;\n\"(U|k)\" smooth;\nflag;\n;\ngeom 2D;\nminus -;\n");
    EXPECT_TRUE(d.found("div(phi,U)"));
    EXPECT_EQ(d.stream("div(phi,U)").size(), 2u);
    EXPECT_TRUE(d.found("(U|k)"));
    EXPECT_TRUE(d.stream("flag").empty());
    EXPECT_EQ(d.get<std::string>("geom"), "2D");
    EXPECT_EQ(d.get<std::string>("minus"), "-");
}

TEST(DictionaryParse, ListsOfNumbersWordsAndVectors) {
    const auto d = Dictionary::fromString(R"(
        a (1 2.5 3);
        b 3(1 2 3);
        c 4{0.25};
        e ();
        z 0();
        n (1 -2 3);
        w (soil water "zone 3");
        nw 2(x y);
        v ((0 0 0) (1 0 0));
        nv 2((0 0 1) (1 1 1));
        uv 3{(0 0 1)};
        big 3(10000000000 2 3);
    )");
    EXPECT_EQ(d.get<std::vector<double>>("a"), (std::vector<double>{1, 2.5, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("b"), (std::vector<double>{1, 2, 3}));
    EXPECT_EQ(d.get<std::vector<double>>("c"), (std::vector<double>{0.25, 0.25, 0.25, 0.25}));
    EXPECT_TRUE(d.get<std::vector<double>>("e").empty());
    EXPECT_TRUE(d.get<std::vector<int>>("z").empty());
    EXPECT_EQ(d.get<std::vector<int>>("n"), (std::vector<int>{1, -2, 3}));
    EXPECT_EQ(d.get<std::vector<long>>("big"), (std::vector<long>{10000000000L, 2, 3}));
    EXPECT_EQ(d.get<std::vector<std::string>>("w"), (std::vector<std::string>{"soil", "water", "zone 3"}));
    EXPECT_EQ(d.get<std::vector<std::string>>("nw"), (std::vector<std::string>{"x", "y"}));
    const auto v = d.get<std::vector<Vec3>>("v");
    ASSERT_EQ(v.size(), 2u);
    EXPECT_DOUBLE_EQ(v[1].x, 1);
    const auto nv = d.get<std::vector<Vec3>>("nv");
    ASSERT_EQ(nv.size(), 2u);
    EXPECT_DOUBLE_EQ(nv[0].z, 1);
    EXPECT_DOUBLE_EQ(nv[1].y, 1);
    const auto uv = d.get<std::vector<Vec3>>("uv");
    ASSERT_EQ(uv.size(), 3u);
    for (const auto& p : uv) EXPECT_DOUBLE_EQ(p.z, 1);
}

TEST(DictionaryParse, NestedListRawStream) {
    const auto d =
        Dictionary::fromString("blocks\n(\n    hex (0 1 2 3 4 5 6 7) zone (10 10 1) simpleGrading (1 1 1)\n);\n");
    const auto& t = d.stream("blocks");
    ASSERT_EQ(t.size(), 25u);
    EXPECT_TRUE(t[0].isPunct('('));
    EXPECT_TRUE(t[1].isWord());
    EXPECT_EQ(t[1].text, "hex");
    EXPECT_EQ(t[1].pos.line, 3);
    EXPECT_TRUE(t[2].isPunct('('));
    EXPECT_TRUE(t[3].isNumber());
    EXPECT_TRUE(t[3].integer);
    EXPECT_EQ(t[10].number, 7);
    EXPECT_EQ(t[12].text, "zone");
    EXPECT_EQ(t[18].text, "simpleGrading");
    EXPECT_TRUE(t[24].isPunct(')'));
}

TEST(DictionaryParse, DimensionedEntries) {
    const auto d = Dictionary::fromString(R"(
        rho    [1 -3 0 0 0 0 0] 2000;
        rhoOld rhoOld [1 -3 0 0 0 0 0] 2000;
        rhoW   [kg/m^3] 1000;
        nuW    nu [m^2/s] 1e-6;
        g      [0 1 -2 0 0 0 0] (0 0 -9.81);
        n      [0 0 0 0 0 0 0] 3;
    )");
    EXPECT_DOUBLE_EQ(d.get<double>("rho"), 2000);
    EXPECT_DOUBLE_EQ(d.get<double>("rhoOld"), 2000);
    EXPECT_DOUBLE_EQ(d.get<double>("rhoW"), 1000);
    EXPECT_DOUBLE_EQ(d.get<double>("nuW"), 1e-6);
    EXPECT_DOUBLE_EQ(d.get<Vec3>("g").z, -9.81);
    EXPECT_EQ(d.get<int>("n"), 3);
}

TEST(DictionaryParse, NumbersRememberIntegerness) {
    const auto d = Dictionary::fromString("a 3; b 3.0; c 1e2; d 0.1;");
    EXPECT_TRUE(d.stream("a")[0].integer);
    EXPECT_FALSE(d.stream("b")[0].integer);
    EXPECT_FALSE(d.stream("c")[0].integer);
    EXPECT_EQ(d.stream("d")[0].text, "0.1");
    EXPECT_EQ(d.get<int>("a"), 3);
    EXPECT_DOUBLE_EQ(d.get<double>("c"), 100);
}

TEST(DictionaryParse, ListOfDictionariesKeepsSemicolons) {
    const auto d = Dictionary::fromString("functions ( probe { type probes; n 2; } );\nafter 1;\n");
    const auto& t = d.stream("functions");
    EXPECT_EQ(t.size(), 11u);
    EXPECT_DOUBLE_EQ(d.get<double>("after"), 1);
}

TEST(DictionaryParse, CopiesAreDeep) {
    const auto d = Dictionary::fromString("s { a 1; t { b 2; } }");
    Dictionary c = d;
    c.entries()[0].dict->set("a", "5");
    EXPECT_DOUBLE_EQ(d.subDict("s").get<double>("a"), 1);
    EXPECT_DOUBLE_EQ(c.subDict("s").get<double>("a"), 5);
    Dictionary m = std::move(c);
    EXPECT_DOUBLE_EQ(m.subDict("s").subDict("t").get<double>("b"), 2);
}

TEST(DictionaryParse, OpenFoamMultiLineLayouts) {
    // from OpenFOAM's own templates (blockMeshDict, mixtureAdiabaticFlameTDict)
    const auto d =
        Dictionary::fromString("boxMesh\n(10 10 1)\nsimpleGrading (1 1 1);\n"
                               "reactants\n3\n(\n    H2 0.29577\n    O2 0.14788\n    N2 0.55635\n)\nhydrogen;\n");
    EXPECT_EQ(d.stream("boxMesh").size(), 11u);
    EXPECT_EQ(d.stream("reactants").size(), 10u);
}

TEST(DictionaryParse, PatternKeys) {
    const auto d = Dictionary::fromString(R"foam(
        solvers
        {
            p { solver GAMG; tolerance 1e-6; }
            "(U|k|epsilon)" { solver smoothSolver; tolerance 1e-5; }
            "(U|k|epsilon)Final" { $U; relTol 0; }
            "k.*" { solver PBiCG; }
        }
    )foam");
    const auto& s = d.subDict("solvers");
    EXPECT_EQ(s.subDict("U").get<std::string>("solver"), "smoothSolver");
    EXPECT_EQ(s.subDict("kFinal").get<std::string>("solver"), "PBiCG"); // the last pattern wins
    EXPECT_EQ(s.subDict("epsilonFinal").get<std::string>("solver"), "smoothSolver");
    EXPECT_DOUBLE_EQ(s.subDict("UFinal").get<double>("relTol"), 0);
    EXPECT_DOUBLE_EQ(s.subDict("UFinal").get<double>("tolerance"), 1e-5);
    EXPECT_TRUE(s.found("epsilon"));
    EXPECT_FALSE(s.found("omega"));
    EXPECT_DOUBLE_EQ(d.get<double>("solvers/p/tolerance"), 1e-6);
    // only quoted keys are patterns, and they stay quoted when written
    const auto w = Dictionary::fromString("div((phi|U),k) a;\n\"(U|k)\" b;\n");
    EXPECT_FALSE(w.found("divphi,k"));
    EXPECT_TRUE(w.found("div((phi|U),k)"));
    EXPECT_TRUE(w.found("k"));
    EXPECT_EQ(w.toString(), "div((phi|U),k)  a;\n\"(U|k)\"         b;\n");
}
