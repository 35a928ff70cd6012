// Tokenizer for OpenFOAM dictionary text: words, numbers, strings, punctuation, comments.
#include "core/dictionary/DictionaryDetail.H"

#include <cctype>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>

namespace sgf::dictionaryDetail {

namespace {

bool isSpace(char c) { return std::isspace(static_cast<unsigned char>(c)) != 0; }
bool isDigit(char c) { return std::isdigit(static_cast<unsigned char>(c)) != 0; }

/// Characters that end a word (OpenFOAM word::valid, plus brackets).
bool isDelim(char c) {
    return isSpace(c) || c == '"' || c == '\'' || c == '/' || c == ';' || c == '{' || c == '}' || c == '[' || c == ']';
}

class Lexer {
public:
    Lexer(const std::string& s, const std::shared_ptr<const std::string>& file) : s_(s), file_(file) {}

    TokenList run() {
        rejectControlBytes();
        for (;;) {
            skipSpaceAndComments();
            if (i_ >= s_.size()) break;
            const char c = s_[i_];
            if (c == '"')
                readString();
            else if (c == '#')
                readHash();
            else if (c == '$')
                readVariable();
            else if (std::strchr("()[]{};,/'", c)) {
                push(Token::Kind::punct, std::string(1, c), line_);
                ++i_;
            } else
                readWordOrNumber();
        }
        return std::move(out_);
    }

private:
    const std::string& s_;
    std::shared_ptr<const std::string> file_;
    std::size_t i_ = 0;
    int line_ = 1;
    TokenList out_;

    char at(std::size_t k) const { return k < s_.size() ? s_[k] : '\0'; }

    [[noreturn]] void fail(int line, const std::string& msg) const {
        throw InputError(SourcePos{file_, line}.str() + ": " + msg);
    }

    /// A control byte (NUL, ESC, ...) is no part of a dictionary: the file is binary or damaged.
    /// Refused here, so that no keyword or message carries one (a NUL would cut the message).
    void rejectControlBytes() const {
        int line = 1;
        for (const char ch : s_) {
            const auto c = static_cast<unsigned char>(ch);
            if (c == '\n')
                ++line;
            else if ((c < 0x20 && c != '\t' && c != '\r' && c != '\f' && c != '\v') || c == 0x7f) {
                char hex[8];
                std::snprintf(hex, sizeof hex, "0x%02x", c);
                fail(line,
                     std::string("invalid byte ") + hex +
                         " (a control character: is this a text file? dictionaries are plain text)");
            }
        }
    }

    void push(Token::Kind k, std::string text, int line) {
        Token t;
        t.kind = k;
        t.text = std::move(text);
        t.pos = SourcePos{file_, line};
        out_.push_back(std::move(t));
    }

    void skipSpaceAndComments() {
        while (i_ < s_.size()) {
            const char c = s_[i_];
            if (isSpace(c)) {
                if (c == '\n') ++line_;
                ++i_;
            } else if (c == '/' && at(i_ + 1) == '/') {
                while (i_ < s_.size() && s_[i_] != '\n') ++i_;
            } else if (c == '/' && at(i_ + 1) == '*') {
                const int start = line_;
                const std::size_t e = s_.find("*/", i_ + 2);
                if (e == std::string::npos) fail(start, "unterminated comment: '/*' is never closed by '*/'");
                countLines(i_, e + 2);
                i_ = e + 2;
            } else {
                break;
            }
        }
    }

    void countLines(std::size_t from, std::size_t to) {
        for (std::size_t k = from; k < to && k < s_.size(); ++k)
            if (s_[k] == '\n') ++line_;
    }

    void readString() {
        const int start = line_;
        std::string v;
        ++i_;
        for (;;) {
            if (i_ >= s_.size()) fail(start, "unterminated string: missing closing '\"'");
            const char c = s_[i_];
            if (c == '\\' && at(i_ + 1) == '"') {
                v += '"';
                i_ += 2;
            } else if (c == '\\' && at(i_ + 1) == '\n') { // escaped newline: kept (as OpenFOAM does)
                v += '\n';
                ++line_;
                i_ += 2;
            } else if (c == '\\' && at(i_ + 1) == '\\') { // kept as is (as OpenFOAM does)
                v += "\\\\";
                i_ += 2;
            } else if (c == '"') {
                ++i_;
                break;
            } else if (c == '\n') {
                fail(start, "unterminated string: missing closing '\"' before the end of the line");
            } else {
                v += c;
                ++i_;
            }
        }
        push(Token::Kind::string, std::move(v), start);
    }

    /// Text between a '{' at i_ and its matching '}'; i_ ends after the '}'.
    std::string readBraced(const char* what) {
        const int start = line_;
        int depth = 0;
        const std::size_t open = i_;
        for (std::size_t k = i_; k < s_.size(); ++k) {
            if (s_[k] == '{')
                ++depth;
            else if (s_[k] == '}' && --depth == 0) {
                countLines(open, k);
                i_ = k + 1;
                return s_.substr(open + 1, k - open - 1);
            }
        }
        fail(start, std::string("unbalanced braces: '{' of ") + what + " is never closed");
    }

    void readHash() {
        const int start = line_;
        if (at(i_ + 1) == '{') { // verbatim #{ ... #}
            const std::size_t e = s_.find("#}", i_ + 2);
            if (e == std::string::npos) fail(start, "unterminated verbatim text: '#{' without '#}'");
            std::string v = s_.substr(i_ + 2, e - i_ - 2);
            countLines(i_, e);
            i_ = e + 2;
            push(Token::Kind::string, std::move(v), start);
            return;
        }
        std::size_t j = i_ + 1;
        while (j < s_.size() && !isDelim(s_[j]) && s_[j] != '(' && s_[j] != ')') ++j;
        push(Token::Kind::word, s_.substr(i_, j - i_), start);
        i_ = j;
        if (out_.back().text == "#eval") {
            const std::size_t save = i_;
            const int saveLine = line_;
            skipSpaceAndComments();
            if (at(i_) == '{') {
                const int braceLine = line_;
                std::string body = readBraced("#eval");
                push(Token::Kind::string, std::move(body), braceLine);
            } else {
                i_ = save;
                line_ = saveLine;
            }
        }
    }

    /// End of a word starting at `from`: stops at a delimiter or an unbalanced ')';
    /// an unbalanced '(' is left out of the word ("hex(0" -> "hex").
    std::size_t wordEnd(std::size_t from, bool allowSlash) const {
        std::size_t j = from;
        int depth = 0;
        std::size_t firstOpen = std::string::npos;
        while (j < s_.size()) {
            const char c = s_[j];
            if (c == '/' && allowSlash && at(j + 1) != '/' && at(j + 1) != '*') {
                ++j;
                continue;
            }
            if (isDelim(c)) break;
            if (c == '(') {
                if (depth == 0) firstOpen = j;
                ++depth;
            } else if (c == ')') {
                if (depth == 0) break;
                --depth;
            }
            ++j;
        }
        if (depth > 0) j = firstOpen;
        return j;
    }

    void readVariable() {
        const int start = line_;
        if (at(i_ + 1) == '{') {
            ++i_;
            std::string body = readBraced("${...}");
            push(Token::Kind::word, "${" + body + "}", start);
            return;
        }
        const std::size_t j = wordEnd(i_ + 1, true);
        push(Token::Kind::word, s_.substr(i_, j - i_), start);
        i_ = j;
    }

    bool numberStart(std::size_t k) const {
        const char c = at(k);
        if (isDigit(c)) return true;
        if (c == '.') return isDigit(at(k + 1));
        if (c == '+' || c == '-') return isDigit(at(k + 1)) || (at(k + 1) == '.' && isDigit(at(k + 2)));
        return false;
    }

    void readWordOrNumber() {
        const int start = line_;
        if (numberStart(i_)) {
            std::size_t j = i_;
            while (j < s_.size() && (isDigit(s_[j]) || std::strchr(".eE+-", s_[j]))) ++j;
            const std::string cand = s_.substr(i_, j - i_);
            char* end = nullptr;
            const double v = std::strtod(cand.c_str(), &end);
            const char nx = at(j);
            const bool delimAfter = j >= s_.size() || isDelim(nx) || nx == '(' || nx == ')' || nx == ',';
            if (end == cand.c_str() + cand.size() && delimAfter) {
                if (!std::isfinite(v))
                    fail(start, "number '" + cand + "' is beyond the range of a double (about 1.8e308)");
                push(Token::Kind::number, cand, start);
                out_.back().number = v;
                out_.back().integer = cand.find_first_of(".eE") == std::string::npos;
                i_ = j;
                return;
            }
        }
        std::size_t j = wordEnd(i_, false);
        if (j == i_) j = i_ + 1; // cannot happen for valid input; never loop forever
        push(Token::Kind::word, s_.substr(i_, j - i_), start);
        i_ = j;
    }
};

} // namespace

TokenList tokenize(const std::string& text, const std::shared_ptr<const std::string>& file) {
    return Lexer(text, file).run();
}

std::string quoted(const std::string& s) {
    std::string r = "\"";
    for (char c : s) {
        if (c == '"' || c == '\n') r += '\\';
        r += c;
    }
    return r + '"';
}

std::string tokenText(const Token& t) {
    if (t.kind == Token::Kind::string) return quoted(t.text);
    if (t.kind == Token::Kind::number && t.text.empty()) return formatNumber(t.number);
    return t.text;
}

std::string joinTokens(const TokenList& t, std::size_t begin, std::size_t end) {
    if (end > t.size()) end = t.size();
    std::string r;
    for (std::size_t k = begin; k < end; ++k) {
        if (k > begin) {
            const Token& a = t[k - 1];
            const Token& b = t[k];
            const bool tight = a.isPunct('(') || a.isPunct('[') || a.isPunct('{') || b.isPunct(')') || b.isPunct(']') ||
                b.isPunct('}') || b.isPunct(';');
            if (!tight) r += ' ';
        }
        r += tokenText(t[k]);
    }
    return r;
}

std::string shorten(const std::string& s, std::size_t max) {
    std::string r;
    for (char c : s) r += (c == '\n' || c == '\t') ? ' ' : c;
    if (r.size() > max) r = r.substr(0, max) + " ...";
    return r;
}

std::string formatNumber(double v) {
    if (v == 0) return "0";
    char buf[64];
    for (int prec = 15; prec <= 17; ++prec) {
        std::snprintf(buf, sizeof buf, "%.*g", prec, v);
        if (std::strtod(buf, nullptr) == v) break;
    }
    return buf;
}

Token numberToken(double v, const SourcePos& pos) {
    Token t;
    t.kind = Token::Kind::number;
    t.number = v;
    t.text = formatNumber(v);
    t.integer = std::floor(v) == v && std::fabs(v) < 1e15 && t.text.find_first_of(".eE") == std::string::npos;
    t.pos = pos;
    return t;
}

bool isPlainWord(const std::string& s) {
    if (s.empty() || s[0] == '$' || s[0] == '#') return false;
    try {
        const TokenList t = tokenize(s, nullptr);
        return t.size() == 1 && t[0].kind == Token::Kind::word && t[0].text == s;
    } catch (const InputError&) { return false; }
}

} // namespace sgf::dictionaryDetail
