#pragma once
/*---------------------------------------------------------------------------*\
Description
    Internals of the dictionary reader shared by Tokenizer.C, Eval.C,
    Parser.C, Dictionary.C and DictionaryGet.C. Not for use outside
    src/core/dictionary.
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"

#include <cstddef>
#include <string>
#include <vector>

namespace sgf::dictionaryDetail {

/// Deepest nesting of dictionaries and lists (together, across #include files) and of
/// #eval parentheses and operators that a reading accepts (Dictionary.H, "Limits").
constexpr int kMaxNesting = 1000;

// ---- Tokenizer.C ----
/// Split OpenFOAM text into tokens, dropping comments. `#eval{ ... }` becomes the word
/// `#eval` followed by a string token holding the raw text between the braces;
/// `#{ ... #}` becomes a string token. Throws InputError (unterminated string/comment).
TokenList tokenize(const std::string& text, const std::shared_ptr<const std::string>& file);
/// A token as it is written in a file (strings quoted and escaped).
std::string tokenText(const Token& t);
/// Tokens joined with OpenFOAM spacing: "hex (0 1 2) zone".
std::string joinTokens(const TokenList& t, std::size_t begin = 0, std::size_t end = std::string::npos);
/// Cut long text for messages ("abc ..." ).
std::string shorten(const std::string& s, std::size_t max = 60);
/// Shortest text that reads back as the same double ("0.1", "2000", "1e-05").
std::string formatNumber(double v);
Token numberToken(double v, const SourcePos& pos);
/// True if s can be written without quotes and reads back as one word token.
bool isPlainWord(const std::string& s);
/// s in double quotes, with '"' escaped.
std::string quoted(const std::string& s);

// ---- Eval.C ----
/// Value of an arithmetic expression (no '$' left in it). Throws InputError at pos.
double evaluate(const std::string& expr, const SourcePos& pos);

// ---- Parser.C ----
/// Parse text (from file) into top; clears the parent pointers when done.
void parseInto(Dictionary& top, const std::string& text, const std::shared_ptr<const std::string>& file);

// ---- Dictionary.C ----
std::string joinScope(const std::string& scope, const std::string& key);
/// Set the scope of d (and of its sub-dictionaries) as if d lived at `scope`.
void rescope(Dictionary& d, const std::string& scope);
/// Candidates close to w (Levenshtein), best first, at most max of them.
std::vector<std::string> closeMatches(const std::string& w, const std::vector<std::string>& c, std::size_t max = 5);
/// "a, b, c" (at most max names, then "...").
std::string listNames(const std::vector<std::string>& names, std::size_t max = 30);
/// Entry named key: an exact match, else the last pattern key matching it (OpenFOAM's
/// "(U|k|epsilon)" regular-expression keys), else nullptr.
const Dictionary::Entry* findMatching(const Dictionary& d, const std::string& key);
/// The last quoted (pattern) key of d that matches key, else nullptr.
const Dictionary::Entry* findPattern(const Dictionary& d, const std::string& key);
/// " (missing ';' before 'b' on line 3?)" when a word starts a later line of the value t
/// (for messages about entry key), else "".
std::string missingSemicolonHint(const TokenList& t, const std::string& key);
/// " in 'soil/constitutive'" or "" at the top level.
std::string where(const Dictionary& d);
/// Throw "pos: keyword 'key' in 'scope': msg".
[[noreturn]] void throwAt(const SourcePos& pos, const Dictionary& d, const std::string& key, const std::string& msg);

} // namespace sgf::dictionaryDetail
