// Dictionary: reading entry points, lookup, messages, building and writing.
#include "core/dictionary/DictionaryDetail.H"

#include <algorithm>
#include <fstream>
#include <regex>
#include <sstream>

namespace sgf {

using namespace dictionaryDetail;

std::string SourcePos::str() const {
    std::string r = file ? *file : std::string("<unknown>");
    if (line > 0) r += ":" + std::to_string(line);
    return r;
}

// ---- construction ----

Dictionary::Dictionary(const Dictionary& o) : entries_(o.entries_), scope_(o.scope_), pos_(o.pos_) {
    for (auto& e : entries_)
        if (e.dict) e.dict = std::make_shared<Dictionary>(*e.dict);
}

Dictionary& Dictionary::operator=(const Dictionary& o) {
    if (this != &o) {
        Dictionary tmp(o);
        *this = std::move(tmp);
    }
    return *this;
}

Dictionary Dictionary::fromFile(const std::filesystem::path& file) {
    std::ifstream in(file, std::ios::binary);
    std::error_code ec;
    if (!in || !std::filesystem::is_regular_file(file, ec))
        throw InputError(file.string() + ": cannot open dictionary file");
    std::ostringstream ss;
    ss << in.rdbuf();
    return fromString(ss.str(), file.string());
}

Dictionary Dictionary::fromString(const std::string& text, const std::string& sourceName) {
    Dictionary d;
    auto file = std::make_shared<const std::string>(sourceName);
    d.setPos(SourcePos{file, 0});
    parseInto(d, text, file);
    return d;
}

// ---- lookup ----

std::string Dictionary::fileName() const { return pos_.file ? *pos_.file : std::string(); }

const Dictionary::Entry* Dictionary::findEntry(const std::string& key) const {
    if (const Entry* e = findMatching(*this, key)) return e;
    const auto slash = key.find('/');
    if (slash != std::string::npos && slash > 0) { // "a/b/c": walk down
        if (const Entry* e = findMatching(*this, key.substr(0, slash)); e && e->dict)
            return e->dict->findEntry(key.substr(slash + 1));
    }
    return nullptr;
}

bool Dictionary::found(const std::string& key) const { return findEntry(key) != nullptr; }

bool Dictionary::isDict(const std::string& key) const {
    const Entry* e = findEntry(key);
    return e && e->dict;
}

std::vector<std::string> Dictionary::keys() const {
    std::vector<std::string> r;
    r.reserve(entries_.size());
    for (const auto& e : entries_) r.push_back(e.key);
    return r;
}

namespace {
[[noreturn]] void undefinedKey(const Dictionary& d, const std::string& key) {
    std::string msg = "keyword '" + key + "' is undefined in " +
        (d.scope().empty() ? std::string("the top level") : "dictionary '" + d.scope() + "'") + " (" + d.pos().str() +
        ")";
    const std::string best = closestMatch(key, d.keys());
    if (!best.empty()) msg += "; did you mean '" + best + "'?";
    for (const auto& e : d.entries()) // "a (1 2)\nkey 3;": key hidden in a's value
        for (std::size_t i = 1; i < e.tokens.size(); ++i)
            if (e.tokens[i].isWord() && e.tokens[i].text == key && e.tokens[i].pos.line > e.tokens[i - 1].pos.line)
                throw InputError(msg + "; '" + key + "' appears inside the value of entry '" + e.key + "' at " +
                                 e.tokens[i].pos.str() + ": missing ';' before it?");
    throw InputError(msg);
}
} // namespace

const Dictionary& Dictionary::subDict(const std::string& key) const {
    const Entry* e = findEntry(key);
    if (!e) undefinedKey(*this, key);
    if (!e->dict)
        throwAt(e->pos, *this, key,
                "expected a sub-dictionary '" + key + " { ... }', found '" + shorten(joinTokens(e->tokens)) + "'");
    return *e->dict;
}

const Dictionary* Dictionary::findDict(const std::string& key) const {
    const Entry* e = findEntry(key);
    return e && e->dict ? e->dict.get() : nullptr;
}

Dictionary Dictionary::subOrEmptyDict(const std::string& key) const {
    if (const Dictionary* d = findDict(key)) return *d;
    if (found(key)) subDict(key); // throws: a primitive entry of that name
    Dictionary d;
    d.setScope(joinScope(scope_, key));
    d.setPos(pos_);
    return d;
}

const TokenList& Dictionary::stream(const std::string& key) const {
    const Entry* e = findEntry(key);
    if (!e) undefinedKey(*this, key);
    if (e->dict) throwAt(e->pos, *this, key, "expected a value, found a sub-dictionary { ... }");
    return e->tokens;
}

SourcePos Dictionary::keyPos(const std::string& key) const {
    const Entry* e = findEntry(key);
    return e ? e->pos : pos_;
}

SourcePos Dictionary::elementPos(const std::string& key, std::size_t k) const {
    const Entry* e = findEntry(key);
    if (!e || e->dict) return keyPos(key);
    const TokenList& t = e->tokens;
    std::size_t i = !t.empty() && t[0].isNumber() ? 1 : 0; // N( ... )
    if (i >= t.size() || !t[i].isPunct('(')) return e->pos;
    std::size_t n = 0;
    for (int depth = 0; i < t.size(); ++i) {
        if (depth == 1 && !t[i].isPunct(')') && n++ == k) return t[i].pos; // an element starts
        if (t[i].isPunct('('))
            ++depth;
        else if (t[i].isPunct(')'))
            --depth;
        if (depth == 0) break;
    }
    return e->pos;
}

std::string Dictionary::getWord(const std::string& key, const std::vector<std::string>& choices) const {
    const std::string w = get<std::string>(key);
    if (std::find(choices.begin(), choices.end(), w) != choices.end()) return w;
    const std::string best = closestMatch(w, choices);
    const TokenList& t = stream(key);
    throwAt(t.empty() ? keyPos(key) : t[0].pos, *this, key,
            "'" + w + "' is not a valid choice" + (best.empty() ? "" : "; did you mean '" + best + "'?") +
                " Valid choices: " + listNames(choices, 100));
}

std::string Dictionary::getWordOrDefault(const std::string& key, const std::vector<std::string>& choices,
                                         const std::string& deflt) const {
    return found(key) ? getWord(key, choices) : deflt;
}

void Dictionary::checkKeywords(std::initializer_list<std::string_view> allowed) const {
    std::vector<std::string> v;
    for (auto s : allowed) v.emplace_back(s);
    checkKeywords(v);
}

void Dictionary::checkKeywords(const std::vector<std::string>& allowed) const {
    for (const auto& e : entries_) {
        if (std::find(allowed.begin(), allowed.end(), e.key) != allowed.end()) continue;
        if (scope_.empty() && e.key == "FoamFile") continue;
        const std::string best = closestMatch(e.key, allowed);
        throw InputError(e.pos.str() + ": unknown keyword '" + e.key + "'" + where(*this) + ";" +
                         (best.empty() ? "" : " did you mean '" + best + "'?") +
                         " Valid keywords: " + listNames(allowed, 100));
    }
}

void Dictionary::error(const std::string& key, const std::string& msg) const {
    if (key.empty()) {
        throw InputError(pos_.str() + ": " + (scope_.empty() ? "" : "dictionary '" + scope_ + "': ") + msg);
    }
    throwAt(keyPos(key), *this, key, msg);
}

void Dictionary::errorAt(const SourcePos& pos, const std::string& key, const std::string& msg) const {
    throwAt(pos, *this, key, msg);
}

// ---- building and writing ----

void Dictionary::set(const std::string& key, const std::string& valueText) {
    auto src = std::make_shared<const std::string>("<set '" + joinScope(scope_, key) + "'>");
    TokenList t = tokenize(valueText, src);
    std::vector<char> open;
    for (const Token& x : t) {
        const bool bad = (x.isPunct(';') && (open.empty() || open.back() != '{')) ||
            ((x.isPunct(')') || x.isPunct(']') || x.isPunct('}')) &&
             (open.empty() ||
              open.back() !=
                  (x.text[0] == ')'       ? '('
                       : x.text[0] == ']' ? '['
                                          : '{')));
        if (bad) throw InputError("Dictionary::set('" + key + "'): unbalanced brackets or ';' in '" + valueText + "'");
        if (x.isPunct('(') || x.isPunct('[') || x.isPunct('{'))
            open.push_back(x.text[0]);
        else if (x.isPunct(')') || x.isPunct(']') || x.isPunct('}'))
            open.pop_back();
    }
    if (!open.empty()) throw InputError("Dictionary::set('" + key + "'): unbalanced brackets in '" + valueText + "'");
    for (auto& e : entries_)
        if (e.key == key) {
            e.tokens = std::move(t);
            e.dict.reset();
            return;
        }
    entries_.push_back(Entry{key, SourcePos{pos_.file, 0}, std::move(t), nullptr});
}

void Dictionary::setDict(const std::string& key, const Dictionary& d) {
    auto copy = std::make_shared<Dictionary>(d);
    rescope(*copy, joinScope(scope_, key));
    if (!copy->pos().file) copy->setPos(pos_);
    for (auto& e : entries_)
        if (e.key == key) {
            e.tokens.clear();
            e.dict = std::move(copy);
            return;
        }
    entries_.push_back(Entry{key, pos_, {}, std::move(copy)});
}

void Dictionary::remove(const std::string& key) {
    entries_.erase(std::remove_if(entries_.begin(), entries_.end(), [&](const Entry& e) { return e.key == key; }),
                   entries_.end());
}

std::string Dictionary::toString(int indent) const {
    const std::string pad(4 * static_cast<std::size_t>(std::max(indent, 0)), ' ');
    std::string out;
    for (std::size_t k = 0; k < entries_.size(); ++k) {
        const Entry& e = entries_[k];
        const std::string key = !e.quotedKey && isPlainWord(e.key) ? e.key : quoted(e.key);
        if (e.dict) {
            out += pad + key + "\n" + pad + "{\n" + e.dict->toString(indent + 1) + pad + "}\n";
            if (indent == 0 && k + 1 < entries_.size()) out += "\n";
        } else {
            out += pad + key;
            if (!e.tokens.empty())
                out += std::string(key.size() < 15 ? 16 - key.size() : 1, ' ') + joinTokens(e.tokens);
            out += ";\n";
        }
    }
    return out;
}

std::string foamHeader(const std::string& cls, const std::string& object, const std::string& format,
                       const std::string& location, const std::string& arch) {
    auto word = [](const std::string& s) { return isPlainWord(s) ? s : quoted(s); };
    std::string r = "/*--------------------------------*- C++ -*----------------------------------*\\\n"
                    "  =========                 |\n"
                    "  \\\\      /  F ield         | sphGeoFoam: SPH for soil mechanics\n"
                    "   \\\\    /   O peration     | Files in OpenFOAM format\n"
                    "    \\\\  /    A nd           |\n"
                    "     \\\\/     M anipulation  |\n"
                    "\\*---------------------------------------------------------------------------*/\n"
                    "FoamFile\n{\n";
    r += "    version     2.0;\n";
    r += "    format      " + word(format) + ";\n";
    if (!arch.empty()) r += "    arch        " + quoted(arch) + ";\n";
    r += "    class       " + word(cls) + ";\n";
    if (!location.empty()) r += "    location    " + quoted(location) + ";\n";
    r += "    object      " + word(object) + ";\n}\n";
    r += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return r;
}

// ---- suggestions ----

namespace {
std::size_t levenshtein(const std::string& a, const std::string& b) {
    std::vector<std::size_t> row(b.size() + 1);
    for (std::size_t j = 0; j <= b.size(); ++j) row[j] = j;
    for (std::size_t i = 1; i <= a.size(); ++i) {
        std::size_t diag = row[0];
        row[0] = i;
        for (std::size_t j = 1; j <= b.size(); ++j) {
            const std::size_t up = row[j];
            row[j] = std::min({row[j] + 1, row[j - 1] + 1, diag + (a[i - 1] == b[j - 1] ? 0 : 1)});
            diag = up;
        }
    }
    return row[b.size()];
}
} // namespace

std::string closestMatch(const std::string& word, const std::vector<std::string>& candidates) {
    const auto r = closeMatches(word, candidates, 1);
    return r.empty() ? std::string() : r[0];
}

namespace dictionaryDetail {

std::vector<std::string> closeMatches(const std::string& w, const std::vector<std::string>& c, std::size_t max) {
    const std::size_t limit = std::max<std::size_t>(2, w.size() / 3);
    std::vector<std::pair<std::size_t, std::size_t>> scored; // (distance, index)
    for (std::size_t k = 0; k < c.size(); ++k) {
        const std::size_t dist = levenshtein(w, c[k]);
        if (dist <= limit) scored.emplace_back(dist, k);
    }
    std::stable_sort(scored.begin(), scored.end(), [](const auto& a, const auto& b) { return a.first < b.first; });
    std::vector<std::string> r;
    for (const auto& s : scored) {
        if (r.size() >= max) break;
        if (std::find(r.begin(), r.end(), c[s.second]) == r.end()) r.push_back(c[s.second]);
    }
    return r;
}

std::string listNames(const std::vector<std::string>& names, std::size_t max) {
    std::string r;
    for (std::size_t k = 0; k < names.size() && k < max; ++k) r += (k ? ", " : "") + names[k];
    if (names.size() > max) r += ", ...";
    return r;
}

std::string joinScope(const std::string& scope, const std::string& key) {
    return scope.empty() ? key : scope + "/" + key;
}

void rescope(Dictionary& d, const std::string& scope) {
    d.setScope(scope);
    for (auto& e : d.entries())
        if (e.dict) rescope(*e.dict, joinScope(scope, e.key));
}

const Dictionary::Entry* findMatching(const Dictionary& d, const std::string& key) {
    for (const auto& e : d.entries())
        if (e.key == key) return &e;
    return findPattern(d, key);
}

const Dictionary::Entry* findPattern(const Dictionary& d, const std::string& key) {
    // std::regex recurses on the pattern's nesting and on the text's length: long ones
    // (never a keyword pattern) could overflow the stack, so they match nothing
    constexpr std::size_t kMaxRegex = 256;
    if (key.size() > kMaxRegex) return nullptr;
    const auto& es = d.entries();
    for (auto it = es.rbegin(); it != es.rend(); ++it) {
        if (!it->quotedKey || it->key.size() > kMaxRegex) continue;
        try {
            if (std::regex_match(key, std::regex(it->key, std::regex::extended))) return &*it;
        } catch (const std::regex_error&) { // not a pattern after all
        }
    }
    return nullptr;
}

std::string missingSemicolonHint(const TokenList& t, const std::string& key) {
    for (std::size_t i = 1; i < t.size(); ++i)
        if (t[i].isWord() && t[i].pos.line > t[i - 1].pos.line)
            return " (missing ';' after entry '" + key + "', before '" + t[i].text + "' on line " +
                std::to_string(t[i].pos.line) + "?)";
    return "";
}

std::string where(const Dictionary& d) { return d.scope().empty() ? "" : " in '" + d.scope() + "'"; }

void throwAt(const SourcePos& pos, const Dictionary& d, const std::string& key, const std::string& msg) {
    throw InputError(pos.str() + ": keyword '" + key + "'" + where(d) + ": " + msg);
}

} // namespace dictionaryDetail
} // namespace sgf
