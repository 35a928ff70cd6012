// Dictionary: every error names the file, the line, the keyword and what was expected.
#include "DictionaryTestUtil.H"

using sgf::Dictionary;
using sgf::SymmTensor;
using sgf::Vec3;
using sgfTest::dictData;
using sgfTest::inputErrorOf;
using sgfTest::parseError;

namespace {
/// Message of reading tests/data/dictionary/invalid/<name>; must start with "<path>:<line>: ".
std::string fileError(const std::string& name, int line) {
    const std::string path = dictData("invalid/" + name);
    const std::string msg = inputErrorOf([&] { Dictionary::fromFile(path); });
    EXPECT_EQ(msg.rfind(path + ":" + std::to_string(line) + ": ", 0), 0u) << msg;
    return msg;
}
} // namespace

TEST(DictionaryErrors, MissingSemicolon) {
    EXPECT_HAS(fileError("missingSemicolon", 2), "missing ';' after entry 'a'?");
    EXPECT_HAS(fileError("missingSemicolonBrace", 5), "missing ';' after entry 'nu'?");
    EXPECT_HAS(fileError("missingSemicolonEof", 3), "missing ';' after entry 'b'? (reached the end of the file)");
    EXPECT_HAS(parseError("v ((0 0 0)\n  (1 0 0))\nc 1;\n"), "t:2: missing ';' after entry 'v'?");
    EXPECT_HAS(parseError("a 1\nb 2;\n"), "t:1: missing ';' after entry 'a'?");
    EXPECT_HAS(parseError("s { a 1 }\n"), "t:1: missing ';' after entry 'a'? (found '}' on line 1)");
    EXPECT_HAS(parseError("a"), "t:1: missing ';' after entry 'a'?");
    // values may go on over lines when the new line does not start with a word
    const auto d = Dictionary::fromString("a 1\n  2\n  (3 4);\nb\n  c;\n");
    EXPECT_EQ(d.stream("a").size(), 6u);
    EXPECT_EQ(d.get<std::string>("b"), "c");
}

TEST(DictionaryErrors, MissingSemicolonAfterMultiLineValueIsFoundWhenReading) {
    // OpenFOAM's layout "key\n(...)\nword ...;" is valid, so the parser accepts this file;
    // reading either entry then points at the missing ';'
    const std::string path = dictData("invalid/missingSemicolonList");
    const auto d = Dictionary::fromFile(path);
    EXPECT_HAS(inputErrorOf([&] { d.get<std::vector<Vec3>>("vertices"); }),
               path +
                   ":7: keyword 'vertices': unexpected 'convertToMeters' after the list (missing ';' after "
                   "entry 'vertices'?)");
    EXPECT_HAS(inputErrorOf([&] { d.get<double>("convertToMeters"); }),
               "'convertToMeters' appears inside the value of entry 'vertices' at " + path +
                   ":7: missing ';' before it?");
    const auto e = Dictionary::fromString("a\n  1\nb 2;\n");
    EXPECT_HAS(inputErrorOf([&] { e.get<double>("a"); }),
               "expected a number, found '1 b 2' (missing ';' after entry 'a', before 'b' on line 3?)");
}

TEST(DictionaryErrors, UnbalancedBracesAndBrackets) {
    EXPECT_HAS(fileError("unclosedBrace", 3), "'{' of dictionary 'soil' is never closed");
    EXPECT_HAS(fileError("extraBrace", 6), "'}' without a matching '{'");
    EXPECT_HAS(fileError("unclosedList", 2), "'(' opened at line 2 in entry 'points' is not closed before ';'");
    EXPECT_HAS(fileError("mismatchedBracket", 2), "']' does not match '(' opened at line 2 in entry 'points'");
    EXPECT_HAS(parseError("a (1 2\n"), "t:1: unbalanced brackets: '(' in entry 'a' is never closed");
    EXPECT_HAS(parseError("a 1 2);\n"), "t:1: unbalanced brackets: ')' without a matching '('");
    EXPECT_HAS(parseError("(a 1);\n"), "t:1: expected a keyword, found '('");
}

TEST(DictionaryErrors, UnterminatedStringsAndComments) {
    EXPECT_HAS(fileError("unterminatedString", 2), "unterminated string");
    EXPECT_HAS(fileError("unterminatedComment", 3), "'/*' is never closed");
    EXPECT_HAS(fileError("badEval", 2), "#eval: unexpected end of expression");
}

TEST(DictionaryErrors, WrongListLength) {
    const auto d = Dictionary::fromFile(dictData("invalid/wrongListLength"));
    const std::string msg = inputErrorOf([&] { d.get<std::vector<int>>("ids"); });
    EXPECT_HAS(msg, "invalid/wrongListLength:2: keyword 'ids': wrong list length: expected 3 elements, found 2");
    EXPECT_EQ(parseError("v 2((0 0 0));\n"), "<no error>"); // only checked when read as a list
    const auto v = Dictionary::fromString("v 2((0 0 0));\nw 1{1 2};\n");
    EXPECT_HAS(inputErrorOf([&] { v.get<std::vector<Vec3>>("v"); }), "expected 2 elements, found 1");
    EXPECT_HAS(inputErrorOf([&] { v.get<std::vector<double>>("w"); }), "expected '}' closing the uniform list");
}

TEST(DictionaryErrors, DuplicateKey) {
    EXPECT_HAS(fileError("duplicateKey", 6), "duplicate keyword 'rho' in 'soil' (first at ");
    EXPECT_HAS(fileError("duplicateKey", 6), "invalid/duplicateKey:4)");
}

TEST(DictionaryErrors, UndefinedVariableListsCloseNames) {
    const std::string msg = fileError("undefinedVariable", 5);
    EXPECT_HAS(msg, "undefined variable '$phii' in entry 'psi' in 'soil'");
    EXPECT_HAS(msg, "did you mean '$phi'?");
    const std::string far = parseError("alpha 1; beta 2;\nx $zzzzzz;\n");
    EXPECT_HAS(far, "t:2: undefined variable '$zzzzzz'");
    EXPECT_HAS(far, "names there: alpha, beta");
    EXPECT_HAS(parseError("s { a 1; }\nx $s/b;\n"), "no entry 'b' in 's'");
    EXPECT_HAS(parseError("s 1;\nx $s/b;\n"), "'s' is not a dictionary");
    EXPECT_HAS(parseError("x $../a;\n"), "'..' goes above the top level");
}

TEST(DictionaryErrors, IncludesAndDirectives) {
    EXPECT_HAS(fileError("missingInclude", 2), "cannot open #include file 'noSuchFile'");
    const std::string unk = fileError("unknownDirective", 2);
    EXPECT_HAS(unk, "unknown directive '#incldue' (did you mean '#include'?)");
    EXPECT_HAS(unk, "known: #include");
    EXPECT_HAS(fileError("includeEtc", 2), "#includeEtc is not supported");
    EXPECT_HAS(parseError("a 1;\nb #include \"x\";\n"), "t:2: '#include' cannot be used inside the value of entry 'b'");
}

TEST(DictionaryErrors, TypeMismatch) {
    const auto d = Dictionary::fromFile(dictData("invalid/typeMismatch"));
    const auto& c = d.subDict("soil").subDict("constitutive");
    EXPECT_HAS(inputErrorOf([&] { c.get<double>("phi"); }),
               "invalid/typeMismatch:6: keyword 'phi' in 'soil/constitutive': expected a number, found 'abc'");

    const auto t =
        Dictionary::fromString("n 1.5;\nw abc;\nv (1 2);\nl (1 x 3);\ns (1 2 3);\nq;\nbig 3000000000;\n", "constant/x");
    EXPECT_HAS(inputErrorOf([&] { t.get<int>("n"); }), "constant/x:1: keyword 'n': expected an integer, found '1.5'");
    EXPECT_HAS(inputErrorOf([&] { t.get<bool>("w"); }), "constant/x:2: keyword 'w': expected on|off");
    EXPECT_HAS(inputErrorOf([&] { t.get<Vec3>("v"); }), "expected a vector of 3 numbers (x y z), found '(1 2)'");
    EXPECT_HAS(inputErrorOf([&] { t.get<Vec3>("w"); }), "expected a vector of 3 numbers (x y z), found 'abc'");
    EXPECT_HAS(inputErrorOf([&] { t.get<SymmTensor>("s"); }), "expected a symmetric tensor of 6 numbers");
    EXPECT_HAS(inputErrorOf([&] { t.get<std::vector<double>>("l"); }),
               "constant/x:4: keyword 'l': expected a number (list element), found 'x'");
    EXPECT_HAS(inputErrorOf([&] { t.get<std::vector<double>>("n"); }), "expected a list of numbers");
    EXPECT_HAS(inputErrorOf([&] { t.get<std::string>("v"); }), "expected a word or a quoted string, found '(1 2)'");
    EXPECT_HAS(inputErrorOf([&] { t.get<double>("q"); }),
               "constant/x:6: keyword 'q': expected a number, found nothing");
    EXPECT_HAS(inputErrorOf([&] { t.get<int>("big"); }), "expected an integer in [");
    EXPECT_EQ(t.get<long>("big"), 3000000000L);
    EXPECT_HAS(inputErrorOf([&] { t.get<std::vector<int>>("big"); }), "expected a list of integers");
}

TEST(DictionaryErrors, MissingKeyAndWrongKind) {
    const auto d = Dictionary::fromString("soil\n{\n    e 1;\n    s { }\n}\n", "constant/cloudProperties");
    const auto& soil = d.subDict("soil");
    const std::string msg = inputErrorOf([&] { soil.get<double>("E"); });
    EXPECT_HAS(msg, "keyword 'E' is undefined in dictionary 'soil' (constant/cloudProperties:1)");
    EXPECT_HAS(msg, "did you mean 'e'?");
    EXPECT_HAS(inputErrorOf([&] { d.subDict("water"); }), "keyword 'water' is undefined in the top level");
    EXPECT_HAS(inputErrorOf([&] { soil.subDict("e"); }),
               "constant/cloudProperties:3: keyword 'e' in 'soil': expected a sub-dictionary");
    EXPECT_HAS(inputErrorOf([&] { soil.get<double>("s"); }), "expected a value, found a sub-dictionary");
    EXPECT_HAS(inputErrorOf([&] { d.subOrEmptyDict("soil").subOrEmptyDict("e"); }), "expected a sub-dictionary");
}

TEST(DictionaryErrors, GetWordListsChoices) {
    const auto d = Dictionary::fromString("model MohrColumb;\nother linear;\n", "c");
    const std::vector<std::string> models = {"linearElastic", "DruckerPrager", "MohrCoulomb"};
    const std::string msg = inputErrorOf([&] { d.getWord("model", models); });
    EXPECT_HAS(msg, "c:1: keyword 'model': 'MohrColumb' is not a valid choice; did you mean 'MohrCoulomb'?");
    EXPECT_HAS(msg, "Valid choices: linearElastic, DruckerPrager, MohrCoulomb");
    EXPECT_EQ(d.getWord("other", {"linear", "quadratic"}), "linear");
    EXPECT_EQ(d.getWordOrDefault("missing", models, "MohrCoulomb"), "MohrCoulomb");
    EXPECT_HAS(inputErrorOf([&] { d.getWordOrDefault("model", models, "MohrCoulomb"); }), "not a valid choice");
}

TEST(DictionaryErrors, CheckKeywords) {
    const auto d = Dictionary::fromFile(dictData("invalid/unknownKeyword"));
    const auto& soil = d.subDict("soil");
    const std::string msg = inputErrorOf([&] { soil.checkKeywords({"rho", "phi", "E"}); });
    EXPECT_HAS(msg, "invalid/unknownKeyword:5: unknown keyword 'phii' in 'soil'; did you mean 'phi'?");
    EXPECT_HAS(msg, "Valid keywords: rho, phi, E");
    EXPECT_NO_THROW(soil.checkKeywords({"rho", "phii"}));
    EXPECT_NO_THROW(soil.checkKeywords(std::vector<std::string>{"rho", "phii"}));
    // FoamFile is always allowed at the top level
    const auto top = Dictionary::fromString("FoamFile { version 2.0; }\na 1;\n", "t");
    EXPECT_NO_THROW(top.checkKeywords({"a"}));
    EXPECT_HAS(inputErrorOf([&] { top.checkKeywords({"bbbb"}); }), "t:2: unknown keyword 'a'; Valid keywords: bbbb");
}

TEST(DictionaryErrors, ErrorMethodLocatesTheKeyword) {
    const auto d = Dictionary::fromString("soil\n{\n    nu 0.7;\n}\n", "cp");
    const auto& soil = d.subDict("soil");
    EXPECT_EQ(inputErrorOf([&] { soil.error("nu", "must be below 0.5"); }),
              "cp:3: keyword 'nu' in 'soil': must be below 0.5");
    EXPECT_EQ(inputErrorOf([&] { soil.error("", "needs E or G"); }), "cp:1: dictionary 'soil': needs E or G");
    EXPECT_EQ(inputErrorOf([&] { d.error("", "bad"); }), "cp: bad");
    EXPECT_EQ(inputErrorOf([&] { soil.error("E", "is required"); }), "cp:1: keyword 'E' in 'soil': is required");
}

TEST(DictionaryErrors, ErrorAtOneElementOfAList) {
    const auto d = Dictionary::fromString("points 3\n(\n    (0 0 0)\n    (1 0 0) (2 0\n 0)\n);\n"
                                          "n (1\n 2);\nsoil { x 1; }\n",
                                          "pd");
    EXPECT_EQ(d.elementPos("points", 0).line, 3);
    EXPECT_EQ(d.elementPos("points", 1).line, 4);
    EXPECT_EQ(d.elementPos("points", 2).line, 4); // where the element starts
    EXPECT_EQ(d.elementPos("points", 3).line, 1); // no such element: the keyword
    EXPECT_EQ(d.elementPos("n", 1).line, 8);
    EXPECT_EQ(d.elementPos("soil", 0).line, 9); // not a list
    EXPECT_EQ(inputErrorOf([&] { d.errorAt(d.elementPos("points", 1), "points", "far off"); }),
              "pd:4: keyword 'points': far off");
}

TEST(DictionaryErrors, MissingFile) {
    EXPECT_HAS(inputErrorOf([] { Dictionary::fromFile("/nonexistent/dir/file"); }),
               "/nonexistent/dir/file: cannot open dictionary file");
}
