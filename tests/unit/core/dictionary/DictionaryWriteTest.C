// Dictionary: building, writing (toString, foamHeader), round trips, closestMatch.
#include "DictionaryTestUtil.H"

using sgf::Dictionary;
using sgf::Vec3;
using sgfTest::dictData;
using sgfTest::inputErrorOf;

namespace {
/// Every entry of a and b has the same key, kind and token texts, recursively.
void expectSame(const Dictionary& a, const Dictionary& b) {
    ASSERT_EQ(a.keys(), b.keys()) << "in '" << a.scope() << "'";
    for (const auto& k : a.keys()) {
        ASSERT_EQ(a.isDict(k), b.isDict(k)) << k;
        if (a.isDict(k)) {
            expectSame(a.subDict(k), b.subDict(k));
            continue;
        }
        const auto& ta = a.stream(k);
        const auto& tb = b.stream(k);
        ASSERT_EQ(ta.size(), tb.size()) << k;
        for (std::size_t i = 0; i < ta.size(); ++i) {
            EXPECT_EQ(ta[i].kind, tb[i].kind) << k << "[" << i << "]";
            EXPECT_EQ(ta[i].text, tb[i].text) << k << "[" << i << "]";
            EXPECT_EQ(ta[i].number, tb[i].number) << k << "[" << i << "]";
        }
    }
}
} // namespace

TEST(DictionaryWrite, ToStringRoundTripOfTheTestCase) {
    const auto d = Dictionary::fromFile(dictData("valid/cloudProperties"));
    const std::string text = d.toString();
    const auto back = Dictionary::fromString(text, "roundTrip");
    expectSame(d, back);
    EXPECT_DOUBLE_EQ(back.subDict("soil").get<double>("rho"), 2000);
    EXPECT_DOUBLE_EQ(back.get<double>("h"), 1.3 * 0.01);
    EXPECT_EQ(back.get<std::string>("title"), "column \"collapse\" test");
    EXPECT_EQ(back.get<std::vector<Vec3>>("uniformPoints").size(), 3u);
    EXPECT_EQ(back.toString(), text); // writing is stable
}

TEST(DictionaryWrite, StringsWithQuotesAndNewlinesRoundTrip) {
    // as in OpenFOAM, a backslash before a newline keeps the newline in the string
    const auto d = Dictionary::fromString("a \"line 1\\\nline \\\"2\\\"\";\nb 1;\n");
    EXPECT_EQ(d.get<std::string>("a"), "line 1\nline \"2\"");
    EXPECT_EQ(d.keyPos("b").line, 3);
    const auto back = Dictionary::fromString(d.toString());
    EXPECT_EQ(back.get<std::string>("a"), "line 1\nline \"2\"");
}

TEST(DictionaryWrite, ToStringFormat) {
    const auto d = Dictionary::fromString("a 1;\ns { b (1 2 3); t { c \"x y\"; } }\n\"odd key\" 2;\nempty;\n");
    EXPECT_EQ(d.toString(),
              "a               1;\n"
              "s\n{\n"
              "    b               (1 2 3);\n"
              "    t\n    {\n"
              "        c               \"x y\";\n"
              "    }\n"
              "}\n\n"
              "\"odd key\"       2;\n"
              "empty;\n");
    EXPECT_EQ(d.subDict("s").toString(1),
              "    b               (1 2 3);\n    t\n    {\n        c               \"x y\";\n    }\n");
}

TEST(DictionaryWrite, SetSetDictAndRemove) {
    Dictionary d;
    d.set("rho", "2000");
    d.set("g", "(0 0 -9.81)");
    d.set("model", "MohrCoulomb");
    d.set("title", "\"a title\"");
    d.set("rho", "1800"); // replaces in place
    Dictionary soil;
    soil.set("phi", "30");
    Dictionary inner;
    inner.set("c", "0");
    soil.setDict("cohesion", inner);
    d.setDict("soil", soil);
    EXPECT_EQ(d.keys(), (std::vector<std::string>{"rho", "g", "model", "title", "soil"}));
    EXPECT_DOUBLE_EQ(d.get<double>("rho"), 1800);
    EXPECT_EQ(d.subDict("soil").scope(), "soil");
    EXPECT_EQ(d.subDict("soil").subDict("cohesion").scope(), "soil/cohesion");
    soil.set("phi", "35"); // setDict copied it
    EXPECT_DOUBLE_EQ(d.subDict("soil").get<double>("phi"), 30);

    const auto back = Dictionary::fromString(d.toString());
    expectSame(d, back);
    EXPECT_EQ(back.get<std::string>("title"), "a title");
    EXPECT_DOUBLE_EQ(back.get<Vec3>("g").z, -9.81);

    d.remove("g");
    d.remove("notThere");
    EXPECT_FALSE(d.found("g"));
    d.set("soil", "1"); // a dictionary replaced by a value
    EXPECT_FALSE(d.isDict("soil"));
    EXPECT_THROW(d.set("x", "(1 2"), sgf::InputError);
    EXPECT_THROW(d.set("x", "1; y 2"), sgf::InputError);
    EXPECT_THROW(d.set("x", "1)"), sgf::InputError);
}

TEST(DictionaryWrite, FoamHeaderIsValidOpenFoamText) {
    const std::string h =
        sgf::foamHeader("dictionary", "cloudProperties", "ascii", "constant", "LSB;label=32;scalar=64");
    EXPECT_EQ(h.rfind("/*---", 0), 0u);
    EXPECT_NE(h.find("// * * * * "), std::string::npos);
    Dictionary body;
    body.set("rho", "2000");
    const auto d = Dictionary::fromString(h + body.toString());
    const auto& f = d.subDict("FoamFile");
    EXPECT_EQ(f.keys(), (std::vector<std::string>{"version", "format", "arch", "class", "location", "object"}));
    EXPECT_EQ(f.stream("version")[0].text, "2.0");
    EXPECT_EQ(f.get<std::string>("format"), "ascii");
    EXPECT_EQ(f.get<std::string>("arch"), "LSB;label=32;scalar=64");
    EXPECT_EQ(f.get<std::string>("class"), "dictionary");
    EXPECT_EQ(f.get<std::string>("location"), "constant");
    EXPECT_EQ(f.get<std::string>("object"), "cloudProperties");
    EXPECT_DOUBLE_EQ(d.get<double>("rho"), 2000);

    const auto plain = Dictionary::fromString(sgf::foamHeader("vectorField", "positions", "binary"));
    EXPECT_EQ(plain.subDict("FoamFile").keys(), (std::vector<std::string>{"version", "format", "class", "object"}));
    EXPECT_EQ(plain.subDict("FoamFile").get<std::string>("format"), "binary");
}

TEST(DictionaryWrite, ClosestMatch) {
    const std::vector<std::string> c = {"phi", "psi", "cohesion", "youngsModulus", "E"};
    EXPECT_EQ(sgf::closestMatch("phii", c), "phi");
    EXPECT_EQ(sgf::closestMatch("cohesoin", c), "cohesion");
    EXPECT_EQ(sgf::closestMatch("youngModulus", c), "youngsModulus");
    EXPECT_EQ(sgf::closestMatch("e", c), "E");
    EXPECT_EQ(sgf::closestMatch("phi", c), "phi");
    EXPECT_EQ(sgf::closestMatch("densityOfWater", c), "");
    EXPECT_EQ(sgf::closestMatch("abc", {}), "");
    // limit is max(2, len/3): 12 letters allow 4 edits
    EXPECT_EQ(sgf::closestMatch("abcdefghijkl", {"abcdefgvwxyz"}), "");
    EXPECT_EQ(sgf::closestMatch("abcdefghijkl", {"abcdefghixyz"}), "abcdefghixyz");
}

TEST(DictionaryWrite, SourcePosText) {
    sgf::SourcePos p;
    EXPECT_EQ(p.str(), "<unknown>");
    p.file = std::make_shared<const std::string>("system/controlDict");
    p.line = 7;
    EXPECT_EQ(p.str(), "system/controlDict:7");
    EXPECT_EQ(inputErrorOf([] { Dictionary().error("", "x"); }), "<unknown>: x");
}
