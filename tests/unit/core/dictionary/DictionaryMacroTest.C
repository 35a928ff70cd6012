// Dictionary: $macros, #eval, #include, #remove, #inputMode, overriding rules.
#include "DictionaryTestUtil.H"

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <unistd.h>

using sgf::Dictionary;
using sgfTest::dictData;
using sgfTest::parseError;

TEST(DictionaryMacros, PlainNamesLookUpEnclosingScopes) {
    const auto d = Dictionary::fromString("a 1;\nb { c 2; d $a; e $c; f { g $c; h $a; } }\nv (1 $a 3);\n");
    const auto& b = d.subDict("b");
    EXPECT_DOUBLE_EQ(b.get<double>("d"), 1);
    EXPECT_DOUBLE_EQ(b.get<double>("e"), 2);
    EXPECT_DOUBLE_EQ(b.subDict("f").get<double>("g"), 2);
    EXPECT_DOUBLE_EQ(b.subDict("f").get<double>("h"), 1);
    EXPECT_EQ(d.get<std::vector<double>>("v"), (std::vector<double>{1, 1, 3}));
    EXPECT_EQ(b.stream("d")[0].pos.line, 2); // expanded tokens sit where the $var was
}

TEST(DictionaryMacros, ScopedSlashDotAndColonPaths) {
    const auto d = Dictionary::fromString(R"(
        a 1;
        c2 { y 7; z { w 9; } }
        b
        {
            x ${../c2/y};
            r $:c2.z.w;
            s $/c2/z/w;
            p $..a;
            q ${/a};
        }
        t ${c2/z/w};
        u $c2/z/w;
        v $c2.z.w;
        w $:c2.y;
    )");
    const auto& b = d.subDict("b");
    EXPECT_DOUBLE_EQ(b.get<double>("x"), 7);
    EXPECT_DOUBLE_EQ(b.get<double>("r"), 9);
    EXPECT_DOUBLE_EQ(b.get<double>("s"), 9);
    EXPECT_DOUBLE_EQ(b.get<double>("p"), 1);
    EXPECT_DOUBLE_EQ(b.get<double>("q"), 1);
    EXPECT_DOUBLE_EQ(d.get<double>("t"), 9);
    EXPECT_DOUBLE_EQ(d.get<double>("u"), 9);
    EXPECT_DOUBLE_EQ(d.get<double>("v"), 9);
    EXPECT_DOUBLE_EQ(d.get<double>("w"), 7);
}

TEST(DictionaryMacros, SlashPathStartsInTheCurrentDictionary) {
    // as in OpenFOAM: ${c2/y} inside b does not look for c2 outside b
    const std::string msg = parseError("c2 { y 7; }\nb\n{\n    x ${c2/y};\n}\n");
    EXPECT_HAS(msg, "t:4: undefined variable '${c2/y}'");
    EXPECT_HAS(msg, "no entry 'c2' in 'b'");
}

TEST(DictionaryMacros, MergeDictionaryAtKeywordPosition) {
    const auto d =
        Dictionary::fromString("b { c 2; d 1; e { f 3; g 4; } }\nm { $b; c 5; e { g 6; } }\nn { c 0; $b; }\n");
    const auto& m = d.subDict("m");
    EXPECT_EQ(m.keys(), (std::vector<std::string>{"c", "d", "e"})); // overridden in place
    EXPECT_DOUBLE_EQ(m.get<double>("c"), 5);
    EXPECT_DOUBLE_EQ(m.get<double>("d"), 1);
    EXPECT_DOUBLE_EQ(m.subDict("e").get<double>("f"), 3); // merged sub-dictionary
    EXPECT_DOUBLE_EQ(m.subDict("e").get<double>("g"), 6);
    EXPECT_EQ(m.subDict("e").scope(), "m/e");
    EXPECT_DOUBLE_EQ(d.subDict("n").get<double>("c"), 2); // the merge overrides earlier entries
    EXPECT_DOUBLE_EQ(d.subDict("b").subDict("e").get<double>("g"), 4); // the source is untouched
}

TEST(DictionaryMacros, DictionaryAsAWholeValueIsCopied) {
    const auto d = Dictionary::fromString("b { c 2; e { f 3; } }\na $b;\n");
    ASSERT_TRUE(d.isDict("a"));
    EXPECT_DOUBLE_EQ(d.subDict("a").get<double>("c"), 2);
    EXPECT_EQ(d.subDict("a").subDict("e").scope(), "a/e");
    EXPECT_HAS(parseError("b { c 2; }\na (1 $b);\n"), "t:2: '$b' names a dictionary");
    EXPECT_HAS(parseError("p 1;\n$p;\n"), "t:2: '$p' at keyword position must name a dictionary");
}

TEST(DictionaryMacros, RemoveAndInputMode) {
    const auto d =
        Dictionary::fromString("#inputMode merge\na 1; b 2; c 3; d 4;\n#remove a\n#remove (b \"c\")\na 5;\n");
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"d", "a"}));
    EXPECT_DOUBLE_EQ(d.get<double>("a"), 5); // not a duplicate once removed
    EXPECT_HAS(parseError("#inputMode\n"), "#inputMode: expected");
}

TEST(DictionaryMacros, DuplicateRulesForMergesAndIncludes) {
    // merged entries may be overridden by literal ones, literal ones twice may not
    EXPECT_NO_THROW(Dictionary::fromString("b { x 1; }\nm { $b; x 2; }\n"));
    const std::string msg = parseError("a 1;\nb 2;\na 3;\n");
    EXPECT_HAS(msg, "t:3: duplicate keyword 'a' (first at t:1)");
    EXPECT_HAS(parseError("s { x 1; }\ns { y 2; }\n"), "t:2: duplicate keyword 's' (first at t:1)");
    EXPECT_HAS(parseError("s { t { x 1;\n x 2; } }\n"), "t:2: duplicate keyword 'x' in 's/t' (first at t:1)");
    // the same key in different dictionaries is fine
    EXPECT_NO_THROW(Dictionary::fromString("x 1; s { x 2; t { x 3; } }"));
}

TEST(DictionaryEval, ArithmeticAndFunctions) {
    const auto d = Dictionary::fromString(R"(
        a 2;
        s { b 3; }
        e1 #eval{ 1 + 2*3 };
        e2 #eval{ (1 + 2)*3 };
        e3 #eval{ -2^2 };
        e4 #eval{ 2^3^2 };
        e5 #eval{ 2*-3 };
        e6 #eval{ 10/4 - 1 };
        e7 #eval{ sin(pi()/2) + cos(0) + tan(0) };
        e8 #eval{ asin(1) + acos(1) + atan(1) + atan2(1, 1) };
        e9 #eval{ sqrt(16) + exp(0) + log(1) + log10(1000) + pow(2, 10) };
        e10 #eval{ abs(-3) + min(4, 2) + max(4, 2) + floor(1.7) + ceil(1.2) + round(2.5) };
        e11 #eval{ degToRad(180) - pi };
        e12 #eval{ radToDeg(pi()) };
        e13 #eval{ 2*$a + ${s/b} };
        e14 #eval "3 * $a";
        e15 #eval{ 1e-3 * 2 };
        e16 #eval{ degToRad() * 180 };
        e17 #eval{ 7 % 4 };
        v (1 #eval{ $a + 1 } 3);
    )");
    const double pi = std::acos(-1.0);
    EXPECT_DOUBLE_EQ(d.get<double>("e1"), 7);
    EXPECT_DOUBLE_EQ(d.get<double>("e2"), 9);
    EXPECT_DOUBLE_EQ(d.get<double>("e3"), -4);
    EXPECT_DOUBLE_EQ(d.get<double>("e4"), 512);
    EXPECT_DOUBLE_EQ(d.get<double>("e5"), -6);
    EXPECT_DOUBLE_EQ(d.get<double>("e6"), 1.5);
    EXPECT_DOUBLE_EQ(d.get<double>("e7"), 2);
    EXPECT_DOUBLE_EQ(d.get<double>("e8"), pi / 2 + pi / 2);
    EXPECT_DOUBLE_EQ(d.get<double>("e9"), 4 + 1 + 0 + 3 + 1024);
    EXPECT_DOUBLE_EQ(d.get<double>("e10"), 3 + 2 + 4 + 1 + 2 + 3);
    EXPECT_NEAR(d.get<double>("e11"), 0, 1e-15);
    EXPECT_DOUBLE_EQ(d.get<double>("e12"), 180);
    EXPECT_DOUBLE_EQ(d.get<double>("e13"), 7);
    EXPECT_EQ(d.get<int>("e14"), 6); // an integral result is an integer token
    EXPECT_DOUBLE_EQ(d.get<double>("e15"), 2e-3);
    EXPECT_DOUBLE_EQ(d.get<double>("e16"), pi);
    EXPECT_DOUBLE_EQ(d.get<double>("e17"), 3);
    EXPECT_EQ(d.get<std::vector<double>>("v"), (std::vector<double>{1, 3, 3}));
    EXPECT_TRUE(d.stream("e1")[0].isNumber());
}

TEST(DictionaryEval, MultiLineEvalKeepsLineNumbers) {
    const auto d = Dictionary::fromString("x #eval{\n  1 +\n  2\n};\ny 1;\n");
    EXPECT_DOUBLE_EQ(d.get<double>("x"), 3);
    EXPECT_EQ(d.keyPos("y").line, 5);
}

TEST(DictionaryEval, Errors) {
    EXPECT_HAS(parseError("x #eval{ 2 + };\n"), "t:1: #eval: unexpected end of expression");
    EXPECT_HAS(parseError("x #eval{ 2 3 };\n"), "#eval: unexpected '3'");
    EXPECT_HAS(parseError("x #eval{ (1 + 2 };\n"), "expected ')'");
    const std::string unknown = parseError("x #eval{ sine(1) };\n");
    EXPECT_HAS(unknown, "unknown function or constant 'sine'");
    EXPECT_HAS(unknown, "did you mean 'sin'?");
    EXPECT_HAS(parseError("x #eval{ pow(2) };\n"), "'pow' takes 2 argument(s), found 1");
    EXPECT_HAS(parseError("x #eval{ 1/0 };\n"), "not a finite number");
    EXPECT_HAS(parseError("x #eval{ sqrt(-1) };\n"), "not a finite number");
    EXPECT_HAS(parseError("w abc;\nx #eval{ 2*$w };\n"), "t:2: #eval in entry 'x': '$w' is not a number");
    EXPECT_HAS(parseError("x #eval{ 2*$nope };\n"), "undefined variable '$nope' in #eval of entry 'x'");
    EXPECT_HAS(parseError("x #eval;\n"), "expected #eval{ expression }");
    EXPECT_HAS(parseError("#eval{ 1 }\n"), "#eval can only be used in an entry value");
}

TEST(DictionaryInclude, FilesRelativeToTheIncludingFile) {
    const auto d = Dictionary::fromFile(dictData("valid/cloudProperties"));
    const auto& defaults = d.subDict("soilDefaults");
    EXPECT_EQ(defaults.get<std::string>("model"), "MohrCoulomb");
    EXPECT_FALSE(defaults.get<bool>("dilatant")); // from include/moreDefaults, included by include/
    EXPECT_DOUBLE_EQ(defaults.get<double>("nu"), 0.25); // merged into the included dictionary
    EXPECT_DOUBLE_EQ(defaults.get<double>("E"), 1e7);
    EXPECT_DOUBLE_EQ(d.get<double>("rho0"), 1850); // overrides the included value
    EXPECT_NE(defaults.keyPos("dilatant").str().find("include/moreDefaults:13"), std::string::npos)
        << defaults.keyPos("dilatant").str();
    // the FoamFile header of an included file is dropped; the including file's one stays
    EXPECT_FALSE(defaults.found("FoamFile"));
    EXPECT_EQ(d.subDict("FoamFile").get<std::string>("object"), "cloudProperties");
}

TEST(DictionaryInclude, OptionalAndMissingIncludes) {
    EXPECT_NO_THROW(Dictionary::fromString("#includeIfPresent \"noSuchFile\"\na 1;\n"));
    EXPECT_NO_THROW(Dictionary::fromString("#sinclude \"noSuchFile\"\na 1;\n"));
    const std::string inc = dictData("valid/include/moreDefaults");
    const auto d = Dictionary::fromString("s {\n#include \"" + inc + "\"\n}\n");
    EXPECT_FALSE(d.subDict("s").get<bool>("dilatant"));
    EXPECT_HAS(parseError("#include\n"), "t:1: #include: expected a file name");
}

TEST(DictionaryInclude, EnvironmentVariablesInFileNames) {
    ::setenv("SGF_DICT_TEST_DIR", (std::string(SGF_TEST_DATA) + "/dictionary/valid").c_str(), 1);
    const auto d = Dictionary::fromString("#include \"${SGF_DICT_TEST_DIR}/include/moreDefaults\"\n");
    EXPECT_FALSE(d.get<bool>("dilatant"));
    // without FOAM_CASE set, $FOAM_CASE is the folder above the top file's folder
    ::unsetenv("FOAM_CASE");
    const auto e =
        Dictionary::fromString("#include \"$FOAM_CASE/valid/include/moreDefaults\"\n", dictData("valid/top"));
    EXPECT_FALSE(e.get<bool>("dilatant"));
    // a case's constant/ dictionary including $FOAM_CASE/system/..., read by a relative name from
    // the case folder (as the solver does): the name is absolute, not relative to constant/
    {
        namespace fs = std::filesystem;
        const fs::path dir = fs::temp_directory_path() / ("sgfFoamCase" + std::to_string(::getpid()));
        fs::create_directories(dir / "constant");
        fs::create_directories(dir / "system");
        std::ofstream(dir / "system" / "shared") << "width 0.04;\n";
        std::ofstream(dir / "constant" / "props") << "#include \"$FOAM_CASE/system/shared\"\nP $width;\n";
        struct Back { // back to the working folder and rid of the case, even if the read throws
            fs::path here, dir;
            ~Back() {
                fs::current_path(here);
                fs::remove_all(dir);
            }
        } back{fs::current_path(), dir};
        fs::current_path(dir);
        EXPECT_DOUBLE_EQ(Dictionary::fromFile("constant/props").get<double>("P"), 0.04);
    }
    EXPECT_HAS(parseError("#include \"$SGF_NO_SUCH_VARIABLE/x\"\n"),
               "t:1: undefined environment variable '$SGF_NO_SUCH_VARIABLE' in #include file name");
}
