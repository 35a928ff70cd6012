// Dictionary limits (Dictionary.H, "Limits"): input that would overflow the stack or exhaust
// the memory of the reader is refused with the file and line, never a crash.
#include "DictionaryTestUtil.H"

#include <fstream>
#include <filesystem>

using sgf::Dictionary;
using sgfTest::parseError;

namespace {
std::string repeat(const std::string& s, int n) {
    std::string r;
    for (int i = 0; i < n; ++i) r += s;
    return r;
}
} // namespace

TEST(DictionaryLimits, DeepDictionariesAreRefusedNotACrash) {
    // 6000 levels overflowed the stack of the recursive reader (SIGSEGV)
    EXPECT_HAS(parseError(repeat("a{", 6000) + repeat("}", 6000)), "t:1: dictionaries nested more than 1000 levels");
    // 1000 levels are read
    const Dictionary d = Dictionary::fromString(repeat("a{", 999) + "x 1;" + repeat("}", 999));
    EXPECT_TRUE(d.isDict("a"));
}

TEST(DictionaryLimits, DeepListsAndEvalAreRefused) {
    EXPECT_HAS(parseError("v " + repeat("(", 6000) + repeat(")", 6000) + ";"), "lists nested more than 1000 levels");
    EXPECT_HAS(parseError("v (" + repeat("{", 3000) + repeat("}", 3000) + ");"), "nested more than 1000 levels");
    EXPECT_HAS(parseError("x #eval{" + repeat("(", 6000) + "1" + repeat(")", 6000) + "};"),
               "#eval: nested more than 1000 levels");
    EXPECT_HAS(parseError("x #eval{" + repeat("-", 100000) + "1};"), "#eval: nested more than 1000 levels");
    EXPECT_HAS(parseError("x #eval{" + repeat("2^", 5000) + "1};"), "#eval: nested more than 1000 levels");
    EXPECT_EQ(Dictionary::fromString("x #eval{ ((((2)))) * -(-3) };").get<double>("x"), 6);
}

TEST(DictionaryLimits, ExpansionsThatDoubleLevelAfterLevelAreRefused) {
    std::string text = "a0 (1 2);\n";
    for (int k = 1; k <= 40; ++k) // 2^41 tokens if expanded
        text += "a" + std::to_string(k) + " ($a" + std::to_string(k - 1) + " $a" + std::to_string(k - 1) + ");\n";
    EXPECT_HAS(parseError(text), "$ expansions copied more than 1000000 tokens");
    std::string dicts = "d0 { x 1; y 2; }\n";
    for (int k = 1; k <= 40; ++k)
        dicts +=
            "d" + std::to_string(k) + " { p $d" + std::to_string(k - 1) + "; q $d" + std::to_string(k - 1) + "; }\n";
    EXPECT_HAS(parseError(dicts), "$ expansions copied more than");
}

TEST(DictionaryLimits, IncludeDepthIsLimited) {
    const auto dir = std::filesystem::temp_directory_path() / "sgfIncludeSelf";
    std::filesystem::create_directories(dir);
    std::ofstream(dir / "self") << "#include \"self\"\n";
    const std::string msg = sgfTest::inputErrorOf([&] { Dictionary::fromFile(dir / "self"); });
    EXPECT_HAS(msg, "#include nested more than 30 files deep");
    std::filesystem::remove_all(dir);
}

TEST(DictionaryLimits, ControlBytesAreRefusedWithTheirLine) {
    // a NUL in a keyword cut the message short; now no token can hold one
    const std::string msg = parseError(std::string("a 1;\nb") + '\0' + "c 2;\n");
    EXPECT_HAS(msg, "t:2: invalid byte 0x00");
    EXPECT_HAS(parseError("a 1;\x1b[31m b 2;"), "t:1: invalid byte 0x1b");
    // tabs, carriage returns and bytes of UTF-8 text are fine
    EXPECT_EQ(Dictionary::fromString("a\t1;\r\nb 2; // \xc2\xb0 degrees\n").get<int>("b"), 2);
}

TEST(DictionaryLimits, NumbersBeyondADoubleAreRefused) {
    EXPECT_HAS(parseError("a 1e999;"), "t:1: number '1e999' is beyond the range of a double");
    EXPECT_HAS(parseError("a -1e400;"), "beyond the range");
    EXPECT_EQ(Dictionary::fromString("a 1e-400;").get<double>("a"), 0); // underflow is a number: 0
}

TEST(DictionaryLimits, LongPatternKeysMatchNothingInsteadOfOverflowing) {
    const std::string pattern = "\"" + repeat("(", 3000) + "a" + repeat(")", 3000) + "\" 1;";
    const Dictionary d = Dictionary::fromString(pattern + " b 2;");
    EXPECT_FALSE(d.found("a"));
    EXPECT_EQ(d.get<int>("b"), 2);
}

TEST(DictionaryVariables, UnusedUnknownEntriesAreErrorsUsedOnesVariables) {
    // gravity renamed to g or gravityVector: no longer taken for a user variable
    const auto g = Dictionary::fromString("kernel 1;\ng (0 -9.81 0);\n", "cloudProperties");
    EXPECT_HAS(sgfTest::inputErrorOf([&] {
                   g.checkKeywordsAllowingVariables({"kernel", "gravity"});
               }),
               "cloudProperties:2: unknown keyword 'g': it is no keyword here, and no $g uses it");
    // a near-miss: "did you mean"
    const auto near = Dictionary::fromString("gravty (0 -9.81 0);\n", "cloudProperties");
    EXPECT_HAS(sgfTest::inputErrorOf([&] {
                   near.checkKeywordsAllowingVariables({"kernel", "gravity"});
               }),
               "did you mean 'gravity'?");
    // used by $dx (also inside #eval): a variable
    const auto v = Dictionary::fromString("dx 2;\nL #eval{ 10*$dx };\nkernel $dx;\n");
    EXPECT_NO_THROW(v.checkKeywordsAllowingVariables({"kernel", "L"}));
}

TEST(DictionaryLimits, IntegersBeyondALongNameTheirRange) {
    // 2^63 rounds to the double of LONG_MAX: it passed the range check, then std::stol threw
    // "stol", the whole message
    const auto d = Dictionary::fromString("n 9223372036854775808;\n", "t");
    EXPECT_HAS(sgfTest::inputErrorOf([&] { d.get<long>("n"); }), "t:1: keyword 'n': expected an integer in [");
    const auto v = Dictionary::fromString("v 99999999999( 1 );\n", "t");
    EXPECT_HAS(sgfTest::inputErrorOf([&] { v.get<std::vector<int>>("v"); }), "a list size of at most 1e9");
}
