// Parser: tokens -> Dictionary, with #include, #remove, $macros, #eval and duplicate checks.
#include "core/dictionary/DictionaryDetail.H"

#include <algorithm>
#include <cctype>
#include <cstdlib>
#include <fstream>
#include <map>
#include <unordered_map>
#include <sstream>

namespace sgf::dictionaryDetail {

namespace {

namespace fs = std::filesystem;
using Entry = Dictionary::Entry;

const std::vector<std::string> kDirectives = {"#include", "#includeIfPresent", "#sinclude",
                                              "#remove",  "#inputMode",        "#eval"};

/// Limits of what one reading may build (Dictionary.H, "Limits"): deeper nesting would
/// overflow the stack of the recursive reader, more copies would exhaust the memory.
constexpr int kMaxIncludeDepth = 30;
constexpr std::size_t kMaxExpandedTokens = 1000000;

bool readWholeFile(const fs::path& p, std::string& text) {
    std::error_code ec;
    if (!fs::is_regular_file(p, ec)) return false;
    std::ifstream in(p, std::ios::binary);
    if (!in) return false;
    std::ostringstream ss;
    ss << in.rdbuf();
    text = ss.str();
    return true;
}

std::vector<std::string> keysOf(const Dictionary& d) {
    std::vector<std::string> r;
    for (const auto& e : d.entries()) r.push_back(e.key);
    return r;
}

std::vector<std::string> split(const std::string& s, char sep) {
    std::vector<std::string> r;
    std::string cur;
    for (char c : s) {
        if (c == sep) {
            if (!cur.empty()) r.push_back(cur);
            cur.clear();
        } else
            cur += c;
    }
    if (!cur.empty()) r.push_back(cur);
    return r;
}

struct Cursor {
    TokenList& t; // value tokens are moved out of it into the entries
    std::shared_ptr<const std::string> file;
    int lastLine;
    std::size_t i = 0;
    bool atEnd() const { return i >= t.size(); }
    const Token& peek() const { return t[i]; }
    const Token& next() { return t[i++]; }
    Token& take() { return t[i++]; }
    SourcePos at(int line) const { return SourcePos{file, line}; }
};

class Parser {
public:
    explicit Parser(const std::shared_ptr<const std::string>& topFile) : topFile_(topFile ? *topFile : std::string()) {}

    void parseText(Dictionary& d, const std::string& text, const std::shared_ptr<const std::string>& file, int depth) {
        TokenList toks = tokenize(text, file);
        int lines = 1;
        for (char c : text) lines += c == '\n';
        if (!text.empty() && text.back() == '\n') --lines;
        Cursor c{toks, file, lines};
        parseEntries(d, c, nullptr, depth);
    }

private:
    std::string topFile_;
    int nesting_ = 0; ///< dictionaries open now, across #include files
    std::size_t expanded_ = 0; ///< tokens copied by $ expansion so far
    /// Count tokens copied by a $ expansion; refuse a reading that copies too many.
    void countExpansion(std::size_t n, const Token& at) {
        expanded_ += n;
        if (expanded_ > kMaxExpandedTokens)
            fail(at.pos,
                 "'" + at.text + "': $ expansions copied more than " + std::to_string(kMaxExpandedTokens) +
                     " tokens (does a variable expand to itself, twice, level after level?)");
    }
    static std::size_t tokenCount(const Dictionary& d) {
        std::size_t n = 0;
        for (const auto& e : d.entries()) n += 1 + e.tokens.size() + (e.dict ? tokenCount(*e.dict) : 0);
        return n;
    }
    /// Literal keys per dictionary: where they were written. The file pointer identifies one
    /// reading of one file, so a second literal definition from the same reading is a duplicate.
    std::map<const Dictionary*, std::map<std::string, SourcePos>> literal_;
    /// Position of each key in the dictionaries being read (built when first needed).
    std::unordered_map<const Dictionary*, std::unordered_map<std::string, std::size_t>> index_;

    std::unordered_map<std::string, std::size_t>& indexOf(const Dictionary& d) {
        const auto it = index_.find(&d);
        if (it != index_.end()) return it->second;
        auto& m = index_[&d];
        for (std::size_t k = 0; k < d.entries().size(); ++k) m.emplace(d.entries()[k].key, k);
        return m;
    }
    Entry* findLocal(Dictionary& d, const std::string& key) {
        auto& m = indexOf(d);
        const auto it = m.find(key);
        return it == m.end() ? nullptr : &d.entries()[it->second];
    }
    /// For $variables: the exact key, else a matching pattern key ("(U|k)").
    const Entry* findVar(const Dictionary& d, const std::string& key) {
        if (const Entry* e = findLocal(const_cast<Dictionary&>(d), key)) return e;
        return findPattern(d, key);
    }

    [[noreturn]] static void fail(const SourcePos& p, const std::string& msg) {
        throw InputError(p.str() + ": " + msg);
    }
    static std::string inScope(const Dictionary& d) { return where(d); }

    void forget(const Dictionary& d) {
        literal_.erase(&d);
        index_.erase(&d);
        for (const auto& e : d.entries())
            if (e.dict) forget(*e.dict);
    }

    /// Put e into d, replacing an entry of the same key in place.
    void replaceOrAppend(Dictionary& d, Entry e) {
        if (Entry* ex = findLocal(d, e.key)) {
            if (ex->dict && ex->dict != e.dict) forget(*ex->dict);
            *ex = std::move(e);
        } else {
            indexOf(d)[e.key] = d.entries().size();
            d.entries().push_back(std::move(e));
        }
    }

    void checkDuplicate(Dictionary& d, const Token& key) {
        auto& lits = literal_[&d];
        const auto it = lits.find(key.text);
        if (it != lits.end() && it->second.file.get() == key.pos.file.get())
            fail(key.pos, "duplicate keyword '" + key.text + "'" + inScope(d) + " (first at " + it->second.str() + ")");
    }
    void recordLiteral(Dictionary& d, const Token& key) { literal_[&d][key.text] = key.pos; }

    // ---- entries ----
    void parseEntries(Dictionary& d, Cursor& c, const Token* open, int depth) {
        for (;;) {
            if (c.atEnd()) {
                if (open)
                    fail(open->pos,
                         "unbalanced braces: '{' of dictionary '" + d.scope() +
                             "' is never closed (reached the end of the file at line " + std::to_string(c.lastLine) +
                             ")");
                return;
            }
            const Token& t = c.next();
            if (t.isPunct('}')) {
                if (open) return;
                fail(t.pos, "unbalanced braces: '}' without a matching '{'");
            }
            if (t.isPunct(';')) continue;
            if (t.isWord() && t.text[0] == '#')
                directive(d, c, t, depth);
            else if (t.isWord() && t.text[0] == '$')
                mergeVariable(d, t);
            else if (depth > 0 && !open && t.text == "FoamFile") { // header of an included file
                Dictionary scratch;
                scratch.parent = &d;
                parseEntry(scratch, c, t, depth);
                forget(scratch);
            } else if (t.isWord() || t.kind == Token::Kind::string)
                parseEntry(d, c, t, depth);
            else
                fail(t.pos, "expected a keyword" + inScope(d) + ", found '" + tokenText(t) + "'");
        }
    }

    void parseEntry(Dictionary& d, Cursor& c, const Token& key, int depth) {
        if (c.atEnd()) fail(key.pos, "missing ';' after entry '" + key.text + "'? (reached the end of the file)");
        checkDuplicate(d, key);
        if (c.peek().isPunct('{')) {
            const Token& open = c.next();
            Entry* ex = findLocal(d, key.text);
            Dictionary* target = nullptr;
            if (ex && ex->dict) {
                target = ex->dict.get(); // override of an included/merged dictionary: merge into it
            } else {
                auto nd = std::make_shared<Dictionary>();
                nd->setScope(joinScope(d.scope(), key.text));
                nd->setPos(key.pos);
                target = nd.get();
                replaceOrAppend(d, Entry{key.text, key.pos, {}, nd, key.kind == Token::Kind::string});
            }
            target->parent = &d;
            recordLiteral(d, key);
            if (++nesting_ > kMaxNesting)
                fail(open.pos,
                     "dictionaries nested more than " + std::to_string(kMaxNesting) + " levels deep (at '" +
                         shorten(key.text) + "'; the limit of Dictionary.H)");
            parseEntries(*target, c, &open, depth);
            --nesting_;
            return;
        }
        std::shared_ptr<Dictionary> dictValue;
        TokenList v = collectValue(d, c, key, dictValue);
        if (dictValue) rescope(*dictValue, joinScope(d.scope(), key.text));
        replaceOrAppend(d, Entry{key.text, key.pos, std::move(v), dictValue, key.kind == Token::Kind::string});
        recordLiteral(d, key);
    }

    TokenList collectValue(Dictionary& d, Cursor& c, const Token& key, std::shared_ptr<Dictionary>& dictValue) {
        TokenList out;
        { // size it: tokens up to the ';' that ends the entry (a guess when brackets are wrong)
            std::size_t j = c.i;
            for (int depth = 0; j < c.t.size() && !(depth == 0 && c.t[j].isPunct(';')); ++j)
                depth += c.t[j].isPunct('(') || c.t[j].isPunct('[') || c.t[j].isPunct('{') ? 1
                    : c.t[j].isPunct(')') || c.t[j].isPunct(']') || c.t[j].isPunct('}')    ? -1
                                                                                           : 0;
            out.reserve(j - c.i);
        }
        std::vector<std::pair<char, int>> open; // bracket, line
        int prevLine = key.pos.line;
        std::size_t nRaw = 0;
        const std::string missing = "missing ';' after entry '" + key.text + "'?";
        const bool sameLineStart = !c.atEnd() && c.peek().pos.line == key.pos.line;
        for (;;) {
            if (c.atEnd()) {
                if (!open.empty())
                    fail(c.at(open.back().second),
                         "unbalanced brackets: '" + std::string(1, open.back().first) + "' in entry '" + key.text +
                             "' is never closed (reached the end of the file)");
                fail(c.at(prevLine), missing + " (reached the end of the file)");
            }
            const Token& p = c.peek();
            if (open.empty()) {
                if (p.isPunct(';')) {
                    c.next();
                    return out;
                }
                if (p.isPunct('}'))
                    fail(c.at(prevLine), missing + " (found '}' on line " + std::to_string(p.pos.line) + ")");
                // A value that starts on the keyword's line and goes on with a word at the start
                // of a later line is most likely two entries ("a 1\nb 2;"). OpenFOAM's multi-line
                // layout ("boxMesh\n(1 2 3)\nsimpleGrading (1 1 1);") starts on a new line.
                if (nRaw > 0 && sameLineStart && p.pos.line > prevLine && p.isWord())
                    fail(c.at(prevLine),
                         missing + " (the value goes on with '" + p.text + "' on line " + std::to_string(p.pos.line) +
                             ")");
            }
            Token& t = c.take();
            ++nRaw;
            prevLine = t.pos.line;
            if (t.isPunct('(') || t.isPunct('[') || t.isPunct('{')) {
                if (static_cast<int>(open.size()) + nesting_ >= kMaxNesting)
                    fail(t.pos,
                         "lists nested more than " + std::to_string(kMaxNesting) + " levels deep in entry '" +
                             shorten(key.text) + "' (the limit of Dictionary.H)");
                open.emplace_back(t.text[0], t.pos.line);
                out.push_back(std::move(t));
            } else if (t.isPunct(')') || t.isPunct(']') || t.isPunct('}')) {
                const char want = t.text[0] == ')' ? '(' : t.text[0] == ']' ? '[' : '{';
                if (open.empty())
                    fail(t.pos,
                         "unbalanced brackets: '" + t.text + "' without a matching '" + std::string(1, want) +
                             "' in entry '" + key.text + "'");
                if (open.back().first != want)
                    fail(t.pos,
                         "unbalanced brackets: '" + t.text + "' does not match '" + std::string(1, open.back().first) +
                             "' opened at line " + std::to_string(open.back().second) + " in entry '" + key.text + "'");
                open.pop_back();
                out.push_back(std::move(t));
            } else if (t.isPunct(';')) {
                if (open.back().first != '{')
                    fail(t.pos,
                         "unbalanced brackets: '" + std::string(1, open.back().first) + "' opened at line " +
                             std::to_string(open.back().second) + " in entry '" + key.text +
                             "' is not closed before ';'");
                out.push_back(std::move(t));
            } else if (t.isWord() && t.text[0] == '$') {
                const Entry& e = lookup(d, t, "entry '" + key.text + "'" + where(d));
                const_cast<Entry&>(e).referenced = true;
                countExpansion(e.tokens.size() + (e.dict ? tokenCount(*e.dict) : 0), t);
                if (e.dict) {
                    if (nRaw == 1 && open.empty() && !c.atEnd() && c.peek().isPunct(';')) {
                        dictValue = std::make_shared<Dictionary>(*e.dict);
                        dictValue->setPos(key.pos);
                    } else {
                        fail(t.pos,
                             "'" + t.text + "' names a dictionary: use it alone ('" + key.text + " " + t.text +
                                 ";') or at keyword position to merge it");
                    }
                }
                for (Token x : e.tokens) {
                    x.pos = t.pos;
                    out.push_back(std::move(x));
                }
            } else if (t.isWord() && t.text == "#eval") {
                if (c.atEnd() || c.peek().kind != Token::Kind::string)
                    fail(t.pos, "expected #eval{ expression } or #eval \"expression\" in entry '" + key.text + "'");
                const Token& ex = c.next();
                out.push_back(numberToken(evaluate(expandInExpression(d, ex, key), ex.pos), t.pos));
            } else if (t.isWord() && t.text[0] == '#' && t.text.size() > 1) {
                fail(t.pos,
                     "'" + t.text + "' cannot be used inside the value of entry '" + key.text +
                         "' (missing ';' before it?)");
            } else {
                out.push_back(std::move(t));
            }
        }
    }

    /// Replace $name and ${name} in an #eval expression by the numbers they name.
    std::string expandInExpression(const Dictionary& d, const Token& ex, const Token& key) {
        const std::string& s = ex.text;
        std::string r;
        for (std::size_t i = 0; i < s.size();) {
            if (s[i] != '$') {
                r += s[i++];
                continue;
            }
            std::size_t j = i + 1;
            if (j < s.size() && s[j] == '{') {
                const std::size_t e = s.find('}', j);
                if (e == std::string::npos) fail(ex.pos, "#eval: unterminated '${' in '" + shorten(s) + "'");
                j = e + 1;
            } else {
                while (j < s.size() &&
                       (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_' || s[j] == ':' || s[j] == '.'))
                    ++j;
                while (j > i + 1 && s[j - 1] == '.') --j;
            }
            Token v;
            v.kind = Token::Kind::word;
            v.text = s.substr(i, j - i);
            v.pos = ex.pos;
            const Entry& e = lookup(d, v, "#eval of entry '" + key.text + "'" + where(d));
            const_cast<Entry&>(e).referenced = true;
            if (e.dict || e.tokens.size() != 1 || !e.tokens[0].isNumber())
                fail(ex.pos,
                     "#eval in entry '" + key.text + "': '" + v.text + "' is not a number (it is '" +
                         (e.dict ? std::string("a dictionary") : shorten(joinTokens(e.tokens))) + "')");
            r += "(" + tokenText(e.tokens[0]) + ")";
            i = j;
        }
        return r;
    }

    // ---- $variables ----
    const Entry& lookup(const Dictionary& d, const Token& t, const std::string& usedIn) {
        std::string name = t.text.substr(1);
        if (name.size() >= 2 && name.front() == '{' && name.back() == '}') name = name.substr(1, name.size() - 2);
        if (name.empty()) fail(t.pos, "empty variable name '" + t.text + "' in " + usedIn);
        const Dictionary* root = &d;
        while (root->parent) root = root->parent;
        auto undefined = [&](const std::string& missing, const std::string& what,
                             std::vector<std::string> cands) -> const Entry& {
            std::sort(cands.begin(), cands.end());
            cands.erase(std::unique(cands.begin(), cands.end()), cands.end());
            std::string msg = "undefined variable '" + t.text + "' in " + usedIn + ": " + what;
            const auto close = closeMatches(missing, cands);
            if (!close.empty())
                msg += "; did you mean '$" + close[0] + "'? (close names: " + listNames(close) + ")";
            else if (cands.empty())
                msg += "; no names are defined there";
            else
                msg += "; no similar name is defined (names there: " + listNames(cands, 15) + ")";
            fail(t.pos, msg);
        };
        auto descend = [&](const Dictionary* cur, const std::vector<std::string>& parts,
                           std::size_t from) -> const Entry& {
            const Entry* e = nullptr;
            for (std::size_t k = from; k < parts.size(); ++k) {
                const std::string& p = parts[k];
                if (p == ".") continue;
                if (p == "..") {
                    if (!cur->parent) fail(t.pos, "'" + t.text + "' in " + usedIn + ": '..' goes above the top level");
                    cur = cur->parent;
                    continue;
                }
                e = findVar(*cur, p);
                if (!e)
                    return undefined(p,
                                     "no entry '" + p + "' in " +
                                         (cur->scope().empty() ? "the top level" : "'" + cur->scope() + "'"),
                                     keysOf(*cur));
                if (k + 1 < parts.size()) {
                    if (!e->dict) fail(t.pos, "'" + t.text + "' in " + usedIn + ": '" + p + "' is not a dictionary");
                    cur = e->dict.get();
                }
            }
            if (!e) fail(t.pos, "'" + t.text + "' in " + usedIn + " does not name an entry");
            return *e;
        };
        if (name[0] == ':' || name[0] == '^') return descend(root, split(name.substr(1), '.'), 0);
        if (name.find('/') != std::string::npos) return descend(name[0] == '/' ? root : &d, split(name, '/'), 0);
        if (name[0] == '.') { // $..a: one '.' per level up, then dotted path
            std::size_t dots = name.find_first_not_of('.');
            if (dots == std::string::npos) fail(t.pos, "'" + t.text + "' in " + usedIn + " does not name an entry");
            std::vector<std::string> parts(dots - 1, "..");
            for (auto& p : split(name.substr(dots), '.')) parts.push_back(p);
            return descend(&d, parts, 0);
        }
        // plain name: this dictionary, then the enclosing ones
        std::vector<std::string> visible;
        for (const Dictionary* p = &d; p; p = p->parent) {
            if (const Entry* e = findVar(*p, name)) return *e;
            for (const auto& k : keysOf(*p)) visible.push_back(k);
        }
        if (name.find('.') != std::string::npos) { // a.b.c: first part in scope, then down
            const auto parts = split(name, '.');
            for (const Dictionary* p = &d; p; p = p->parent)
                if (const Entry* e = findVar(*p, parts[0]); e && e->dict) return descend(e->dict.get(), parts, 1);
        }
        return undefined(name, "'" + name + "' is not defined in this or an enclosing dictionary", visible);
    }

    void mergeVariable(Dictionary& d, const Token& t) {
        const Entry& e = lookup(d, t, "keyword position" + where(d));
        const_cast<Entry&>(e).referenced = true;
        if (!e.dict)
            fail(t.pos,
                 "'" + t.text + "' at keyword position must name a dictionary to merge, but it is '" +
                     shorten(joinTokens(e.tokens)) + "' (missing keyword?)");
        countExpansion(tokenCount(*e.dict), t);
        const Dictionary src = *e.dict; // copy: d may be e.dict or contain it
        for (const Entry& x : src.entries()) mergeEntry(d, x);
    }

    void mergeEntry(Dictionary& d, const Entry& x) {
        literal_[&d].erase(x.key);
        Entry* ex = findLocal(d, x.key);
        if (ex && ex->dict && x.dict) {
            for (const Entry& sub : x.dict->entries()) mergeEntry(*ex->dict, sub);
            return;
        }
        Entry n = x;
        if (n.dict) {
            n.dict = std::make_shared<Dictionary>(*x.dict);
            rescope(*n.dict, joinScope(d.scope(), x.key));
        }
        replaceOrAppend(d, std::move(n));
    }

    // ---- #directives ----
    void directive(Dictionary& d, Cursor& c, const Token& t, int depth) {
        const std::string& n = t.text;
        auto argument = [&](const char* what) -> const Token& {
            if (c.atEnd() || !(c.peek().isWord() || c.peek().kind == Token::Kind::string))
                fail(t.pos, n + ": expected " + what + " after it");
            return c.next();
        };
        if (n == "#include" || n == "#includeIfPresent" || n == "#sinclude") {
            include(d, t, argument("a file name"), n != "#include", depth);
        } else if (n == "#includeEtc" || n == "#includeFunc" || n == "#includeFunction" || n == "#codeStream" ||
                   n == "#calc" || n == "#includeModel") {
            fail(t.pos,
                 n + " is not supported by sphGeoFoam" +
                     (n == "#includeEtc" ? std::string(" (copy the file into the case and use #include)") : ""));
        } else if (n == "#remove") {
            std::vector<std::string> keys;
            if (!c.atEnd() && c.peek().isPunct('(')) {
                c.next();
                while (!c.atEnd() && !c.peek().isPunct(')')) keys.push_back(argument("a keyword").text);
                if (c.atEnd()) fail(t.pos, "#remove: unbalanced '(' (no closing ')')");
                c.next();
            } else {
                keys.push_back(argument("a keyword or a list of keywords").text);
            }
            for (const auto& k : keys) {
                auto& es = d.entries();
                for (auto it = es.begin(); it != es.end(); ++it)
                    if (it->key == k) {
                        if (it->dict) forget(*it->dict);
                        es.erase(it);
                        index_.erase(&d);
                        break;
                    }
                literal_[&d].erase(k);
            }
        } else if (n == "#inputMode") {
            argument("a mode (merge, overwrite, ...)"); // ignored
        } else if (n == "#eval") {
            fail(t.pos, "#eval can only be used in an entry value, e.g. 'x #eval{ 2*$a };'");
        } else {
            const std::string best = closestMatch(n, kDirectives);
            fail(t.pos,
                 "unknown directive '" + n + "'" + (best.empty() ? "" : " (did you mean '" + best + "'?)") +
                     "; known: " + listNames(kDirectives) + ", #includeEtc (not supported)");
        }
    }

    std::string expandEnv(const std::string& s, const Token& at) const {
        std::string r;
        for (std::size_t i = 0; i < s.size();) {
            if (s[i] != '$') {
                r += s[i++];
                continue;
            }
            std::size_t j = i + 1;
            std::string name;
            if (j < s.size() && s[j] == '{') {
                const std::size_t e = s.find('}', j);
                if (e == std::string::npos) fail(at.pos, "unterminated '${' in '" + s + "'");
                name = s.substr(j + 1, e - j - 1);
                j = e + 1;
            } else {
                while (j < s.size() && (std::isalnum(static_cast<unsigned char>(s[j])) || s[j] == '_')) ++j;
                name = s.substr(i + 1, j - i - 1);
            }
            if (const char* v = std::getenv(name.c_str()))
                r += v;
            else if (name == "FOAM_CASE") {
                // absolute, as OpenFOAM's: the name is not taken relative to the including file
                const fs::path caseDir = fs::absolute(fs::path(topFile_)).parent_path().parent_path();
                r += caseDir.lexically_normal().string();
            } else
                fail(at.pos, "undefined environment variable '$" + name + "' in #include file name '" + s + "'");
            i = j;
        }
        return r;
    }

    void include(Dictionary& d, const Token& t, const Token& arg, bool optional, int depth) {
        const std::string raw = expandEnv(arg.text, arg);
        fs::path p(raw);
        if (p.is_relative() && t.pos.file) p = fs::path(*t.pos.file).parent_path() / p;
        p = p.lexically_normal();
        if (depth >= kMaxIncludeDepth)
            fail(t.pos,
                 "#include nested more than " + std::to_string(kMaxIncludeDepth) + " files deep (does '" + raw +
                     "' include itself?)");
        std::string text;
        if (!readWholeFile(p, text)) {
            if (optional) return;
            fail(t.pos, "cannot open #include file '" + arg.text + "' (looked for '" + p.string() + "')");
        }
        parseText(d, text, std::make_shared<const std::string>(p.string()), depth + 1);
    }
};

void clearParents(Dictionary& d) {
    d.parent = nullptr;
    for (auto& e : d.entries())
        if (e.dict) clearParents(*e.dict);
}

} // namespace

void parseInto(Dictionary& top, const std::string& text, const std::shared_ptr<const std::string>& file) {
    Parser p(file);
    try {
        p.parseText(top, text, file, 0);
    } catch (...) {
        clearParents(top);
        throw;
    }
    clearParents(top);
}

} // namespace sgf::dictionaryDetail
