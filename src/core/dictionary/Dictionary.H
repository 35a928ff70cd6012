#pragma once
/*---------------------------------------------------------------------------*\
Description
    An OpenFOAM-syntax dictionary: FoamFile header, `key value;` entries,
    sub-dictionaries `name { ... }`, lists `( )`, `N( )`, `N{v}`, `//` and
    block comments, `#include "file"`, `#includeEtc`, `$var`, `${a/b}`,
    `$a/b`, `$:a.b` scoped macros, dimensioned entries
    (`rho [1 -3 0 0 0 0 0] 2000;`, `rho rho [..] 2000;`), `#eval{ }` arithmetic,
    `#remove`, `#inputMode` is ignored.

    Every token remembers its file and line, so every error names them:
        constant/cloudProperties:12: keyword 'phi' in 'soil/constitutive':
        expected a number, found 'abc'

Limits
    A reading refuses, with the file and line: dictionaries and lists nested more
    than 1000 levels deep (kMaxNesting, also #eval's parentheses and signs),
    #include more than 30 files deep, $ expansions that copy more than 1e6
    tokens, control bytes (NUL, ESC, ...), and numbers beyond a double's range.
    Deeper input would overflow the stack or exhaust the memory.

Usage
    auto d = sgf::Dictionary::fromFile("constant/cloudProperties");
    const auto& soil = d.subDict("soil");
    double rho = soil.get<double>("rho");
    double nu  = soil.getOrDefault<double>("nu", 0.3);
    soil.checkKeywords({"rho", "nu", "E"});   // unknown keyword -> "did you mean ...?"
\*---------------------------------------------------------------------------*/
#include "core/error/Error.H"
#include "core/primitives/Vec3.H"

#include <filesystem>
#include <initializer_list>
#include <map>
#include <memory>
#include <string>
#include <string_view>
#include <vector>

namespace sgf {

/// Where a token came from.
struct SourcePos {
    std::shared_ptr<const std::string> file; ///< path as given (may be null for strings)
    int line = 0;
    std::string str() const; ///< "file:line"
};

struct Token {
    enum class Kind { word, string, number, punct };
    Kind kind = Kind::word;
    std::string text; ///< word text, string contents (no quotes), number text, punct char
    double number = 0; ///< value if kind == number
    bool integer = false; ///< number written without '.', 'e'
    SourcePos pos;
    bool isPunct(char c) const { return kind == Kind::punct && text.size() == 1 && text[0] == c; }
    bool isWord() const { return kind == Kind::word; }
    bool isNumber() const { return kind == Kind::number; }
};
using TokenList = std::vector<Token>;

class Dictionary {
public:
    Dictionary() = default;
    /// Copies are deep (sub-dictionaries are copied too); the copy has no parent.
    Dictionary(const Dictionary& o);
    Dictionary& operator=(const Dictionary& o);
    Dictionary(Dictionary&&) noexcept = default;
    Dictionary& operator=(Dictionary&&) noexcept = default;

    /// Parse a file (with #include relative to its folder). Throws InputError.
    static Dictionary fromFile(const std::filesystem::path& file);
    /// Parse text; sourceName is used in error messages.
    static Dictionary fromString(const std::string& text, const std::string& sourceName = "<string>");

    /// Scoped name for messages, e.g. "soil/constitutive" (empty at top level).
    const std::string& scope() const { return scope_; }
    /// File of this dictionary (for messages).
    std::string fileName() const;
    /// Position of the opening of this dictionary (or of the file).
    const SourcePos& pos() const { return pos_; }

    bool found(const std::string& key) const;
    bool isDict(const std::string& key) const;
    /// Keys in order of appearance.
    std::vector<std::string> keys() const;

    const Dictionary& subDict(const std::string& key) const; ///< error if missing or not a dict
    const Dictionary* findDict(const std::string& key) const; ///< nullptr if absent
    Dictionary subOrEmptyDict(const std::string& key) const;

    /// Value tokens of a primitive entry (macros and #eval already expanded).
    const TokenList& stream(const std::string& key) const;
    /// Position of a keyword (for messages).
    SourcePos keyPos(const std::string& key) const;
    /// Position of element k (from 0) of the list entry `key` (its first token; after an optional
    /// count), or of the keyword when the list has no element k. For messages about one element.
    SourcePos elementPos(const std::string& key, std::size_t k) const;

    /// Typed access. Supported T: double, int, long, bool, std::string, Vec3, SymmTensor,
    /// std::vector<double|int|long|std::string|Vec3>. A scalar may be dimensioned.
    template <class T> T get(const std::string& key) const;
    template <class T> T getOrDefault(const std::string& key, const T& deflt) const;
    /// Enumerated word: error lists the valid choices.
    std::string getWord(const std::string& key, const std::vector<std::string>& choices) const;
    std::string getWordOrDefault(const std::string& key, const std::vector<std::string>& choices,
                                 const std::string& deflt) const;

    /// Error for any key not in `allowed`, with "did you mean '...'?".
    void checkKeywords(std::initializer_list<std::string_view> allowed) const;
    void checkKeywords(const std::vector<std::string>& allowed) const;
    /// As checkKeywords, but a primitive entry that is a user variable is accepted: one that a
    /// `$name` of the file uses (`dx 2; L #eval{100*$dx};`, as blockMeshDict users write), or
    /// that comes from an #include'd parameter file. Any other unknown entry is an error, so a
    /// misspelt or renamed keyword (`g`, `gravityVector`, 'particleSpacng') is never taken
    /// silently for a variable.
    void checkKeywordsAllowingVariables(const std::vector<std::string>& allowed) const;

    /// Throw an InputError located at `key` (or at the dictionary if key is empty).
    [[noreturn]] void error(const std::string& key, const std::string& msg) const;
    /// Throw an InputError about `key` located at `pos` (e.g. elementPos(key, k)).
    [[noreturn]] void errorAt(const SourcePos& pos, const std::string& key, const std::string& msg) const;

    // ---- building and writing (for output files and tests) ----
    void set(const std::string& key, const std::string& valueText); ///< value parsed as tokens
    void setDict(const std::string& key, const Dictionary& d);
    void remove(const std::string& key);
    /// OpenFOAM-style text of the entries (no header).
    std::string toString(int indent = 0) const;

    // internal representation (public for the parser and for tools)
    struct Entry {
        std::string key;
        SourcePos pos;
        TokenList tokens; ///< for primitive entries
        std::shared_ptr<Dictionary> dict; ///< for dictionary entries
        bool quotedKey = false; ///< key was a quoted string: a regular expression ("(U|k).*")
        bool referenced = false; ///< a $name of the reading expanded it (a user variable)
    };
    const std::vector<Entry>& entries() const { return entries_; }
    std::vector<Entry>& entries() { return entries_; }
    void setScope(std::string s) { scope_ = std::move(s); }
    void setPos(SourcePos p) { pos_ = std::move(p); }
    Dictionary* parent = nullptr; ///< enclosing dictionary (for $.. scoping during parse)

private:
    const Entry* findEntry(const std::string& key) const;
    std::vector<Entry> entries_;
    std::string scope_;
    SourcePos pos_;
};

/// Header of an OpenFOAM file: FoamFile { version 2.0; format ..; class ..; object ..; }
std::string foamHeader(const std::string& cls, const std::string& object, const std::string& format = "ascii",
                       const std::string& location = "", const std::string& arch = "");

/// Levenshtein-closest of candidates to `word`, or "" when nothing is close.
std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates);

} // namespace sgf
