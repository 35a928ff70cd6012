// setEntryInFile (DictionaryEdit.H): one entry's value changes, the rest of the file stays as
// it was; what cannot be set is an error naming the file, line and key, and changes nothing.
#include "core/dictionary/DictionaryTestUtil.H"
#include "io/DictionaryEdit.H"

#include <filesystem>
#include <fstream>
#include <sstream>

namespace fs = std::filesystem;
using sgf::Dictionary;

namespace {
fs::path writeDict(const std::string& name, const std::string& text) {
    const fs::path d = fs::temp_directory_path() / ("sgfEdit" + std::to_string(::getpid()));
    fs::create_directories(d);
    std::ofstream(d / name) << text;
    return d / name;
}
std::string readText(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
} // namespace

TEST(DictionaryEdit, SetsOneValueAndKeepsCommentsAndLayout) {
    const std::string text = "// header comment\ndx   5;          // spacing [mm]\nL #eval{ 40*$dx };\n"
                             "sand\n{\n    phi  19.8;   // friction\n}\n";
    const fs::path f = writeDict("d1", text);
    sgf::setEntryInFile(f, "dx", "2.5");
    sgf::setEntryInFile(f, "sand/phi", "30");
    EXPECT_EQ(readText(f),
              "// header comment\ndx   2.5;          // spacing [mm]\nL #eval{ 40*$dx };\n"
              "sand\n{\n    phi  30;   // friction\n}\n");
    EXPECT_EQ(Dictionary::fromFile(f).get<double>("L"), 100); // #eval sees the new dx
    fs::remove_all(f.parent_path());
}

TEST(DictionaryEdit, WhatCannotBeSetIsAnErrorAndChangesNothing) {
    const std::string text = "a 1;\nv (1\n 2);\ns { b 2; }\n";
    const fs::path f = writeDict("d2", text);
    EXPECT_HAS(sgfTest::inputErrorOf([&] { sgf::setEntryInFile(f, "nope", "1"); }), "entry 'nope' is not in the file");
    EXPECT_HAS(sgfTest::inputErrorOf([&] { sgf::setEntryInFile(f, "s", "1"); }), "is a dictionary");
    EXPECT_HAS(sgfTest::inputErrorOf([&] { sgf::setEntryInFile(f, "v", "(3 4)"); }), "d2:2: entry 'v' is not written");
    EXPECT_HAS(sgfTest::inputErrorOf([&] { sgf::setEntryInFile(f, "a", "(1 2"); }), "the value '(1 2' does not read");
    EXPECT_EQ(readText(f), text);
    fs::remove_all(f.parent_path());
}
