// Dictionary::get<T>: converting an entry's tokens to values, with located messages.
#include "core/dictionary/DictionaryDetail.H"

#include <climits>
#include <stdexcept>
#include <cmath>
#include <type_traits>

namespace sgf {

using namespace dictionaryDetail;

namespace {

/// Reads values from the tokens of one entry; every failure names the entry.
class Reader {
public:
    Reader(const Dictionary& d, const std::string& key) : d_(d), key_(key), t_(d.stream(key)) {}

    [[noreturn]] void fail(const std::string& expected) const {
        const std::string found = t_.empty() ? "nothing" : "'" + shorten(joinTokens(t_)) + "'";
        throwAt(t_.empty() ? d_.keyPos(key_) : t_[0].pos, d_, key_,
                "expected " + expected + ", found " + found + missingSemicolonHint(t_, key_));
    }
    [[noreturn]] void failAt(std::size_t i, const std::string& expected) const {
        if (i >= t_.size()) fail(expected);
        throwAt(t_[i].pos, d_, key_, "expected " + expected + ", found '" + shorten(tokenText(t_[i])) + "'");
    }

    /// Skip `[dims]` and old-style `name [dims]` in front of a value.
    std::size_t skipDimensions() const {
        std::size_t i = 0;
        if (t_.size() >= 2 && t_[0].isWord() && t_[1].isPunct('[')) i = 1;
        if (i < t_.size() && t_[i].isPunct('[')) {
            while (i < t_.size() && !t_[i].isPunct(']')) ++i;
            if (i == t_.size()) fail("a closing ']' after the dimensions");
            ++i;
        }
        return i;
    }

    double scalar(const char* what) const {
        const std::size_t i = skipDimensions();
        if (i + 1 != t_.size() || !t_[i].isNumber()) fail(what);
        return t_[i].number;
    }

    long integer(long lo, long hi) const {
        const std::size_t i = skipDimensions();
        if (i + 1 != t_.size() || !t_[i].isNumber()) fail("an integer");
        const Token& x = t_[i];
        if (!x.integer) failAt(i, "an integer");
        const std::string range = "an integer in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]";
        if (x.number < static_cast<double>(lo) || x.number > static_cast<double>(hi)) failAt(i, range);
        try { // (LONG_MAX + 1 rounds to the double of LONG_MAX: the text decides)
            return std::stol(x.text);
        } catch (const std::out_of_range&) { failAt(i, range); }
    }

    bool boolean() const {
        static const char* yes[] = {"on", "yes", "true", "y", "t"};
        static const char* no[] = {"off", "no", "false", "n", "f", "none"};
        const char* what = "on|off (or yes|no, true|false, y|n)";
        if (t_.size() != 1) fail(what);
        const Token& x = t_[0];
        if (x.isNumber() && x.integer && (x.number == 0 || x.number == 1)) return x.number == 1;
        if (x.isWord()) {
            for (const char* w : yes)
                if (x.text == w) return true;
            for (const char* w : no)
                if (x.text == w) return false;
        }
        fail(what);
    }

    std::string word() const {
        if (t_.size() != 1 || t_[0].kind == Token::Kind::punct) fail("a word or a quoted string");
        return t_[0].text;
    }

    /// (a b c ...) of n numbers starting at i.
    void numbers(std::size_t& i, double* out, int n, const std::string& what) const {
        if (i >= t_.size() || !t_[i].isPunct('(')) failAt(i, what);
        ++i;
        for (int k = 0; k < n; ++k, ++i) {
            if (i >= t_.size() || !t_[i].isNumber()) failAt(i, what);
            out[k] = t_[i].number;
        }
        if (i >= t_.size() || !t_[i].isPunct(')')) failAt(i, what);
        ++i;
    }

    template <class T, int N> T fixed(const std::string& what) const {
        std::size_t i = skipDimensions();
        double v[N];
        if (t_.size() != i + N + 2 || !t_[i].isPunct('(') || !t_[i + N + 1].isPunct(')')) fail(what);
        for (int k = 0; k < N; ++k) {
            if (!t_[i + 1 + k].isNumber()) fail(what);
            v[k] = t_[i + 1 + k].number;
        }
        if constexpr (N == 3)
            return T(v[0], v[1], v[2]);
        else
            return T(v[0], v[1], v[2], v[3], v[4], v[5]);
    }

    /// ( e e e ), N( e e e ) or N{ e }; elem(i) reads one element and advances i.
    template <class E, class F> std::vector<E> list(const std::string& what, F elem) const {
        std::size_t i = 0;
        long n = -1;
        const std::string expected = "a list " + what;
        if (t_.empty()) fail(expected);
        if (t_[0].isNumber() && t_.size() > 1 && (t_[1].isPunct('(') || t_[1].isPunct('{'))) {
            if (!t_[0].integer || t_[0].number < 0) failAt(0, "a list size (an integer >= 0)");
            if (t_[0].number > 1e9) failAt(0, "a list size of at most 1e9");
            n = std::stol(t_[0].text);
            i = 1;
        }
        std::vector<E> r;
        if (n >= 0 && t_[i].isPunct('{')) { // uniform list N{v}
            ++i;
            const E v = elem(i);
            if (i >= t_.size() || !t_[i].isPunct('}'))
                failAt(i, "'}' closing the uniform list " + t_[0].text + "{...}");
            ++i;
            if (i != t_.size()) trailing(i);
            return std::vector<E>(static_cast<std::size_t>(n), v);
        }
        if (!t_[i].isPunct('(')) fail(expected);
        ++i;
        while (i < t_.size() && !t_[i].isPunct(')')) r.push_back(elem(i));
        if (i >= t_.size()) fail("a closing ')' of the list");
        ++i;
        if (i != t_.size()) trailing(i);
        if (n >= 0 && static_cast<std::size_t>(n) != r.size())
            throwAt(t_[0].pos, d_, key_,
                    "wrong list length: expected " + std::to_string(n) + " elements, found " +
                        std::to_string(r.size()));
        return r;
    }

    [[noreturn]] void trailing(std::size_t i) const {
        throwAt(t_[i].pos, d_, key_,
                "unexpected '" + shorten(tokenText(t_[i])) + "' after the list" +
                    (t_[i].pos.line > t_[i - 1].pos.line ? " (missing ';' after entry '" + key_ + "'?)" : ""));
    }

    const TokenList& tokens() const { return t_; }

private:
    const Dictionary& d_;
    const std::string& key_;
    const TokenList& t_;
};

template <class I> std::vector<I> integerList(const Reader& r) {
    const auto& t = r.tokens();
    return r.list<I>("of integers like (1 2 3), N(...) or N{v}", [&](std::size_t& i) {
        if (!t[i].isNumber() || !t[i].integer) r.failAt(i, "an integer (list element)");
        if (sizeof(I) < sizeof(long) && (t[i].number < INT_MIN || t[i].number > INT_MAX))
            r.failAt(i, "an integer that fits in 32 bits");
        return static_cast<I>(std::stol(t[i++].text));
    });
}

} // namespace

template <class T> T Dictionary::get(const std::string& key) const {
    const Reader r(*this, key);
    const auto& t = r.tokens();
    if constexpr (std::is_same_v<T, double>) {
        return r.scalar("a number");
    } else if constexpr (std::is_same_v<T, int>) {
        return static_cast<int>(r.integer(INT_MIN, INT_MAX));
    } else if constexpr (std::is_same_v<T, long>) {
        return r.integer(LONG_MIN, LONG_MAX);
    } else if constexpr (std::is_same_v<T, bool>) {
        return r.boolean();
    } else if constexpr (std::is_same_v<T, std::string>) {
        return r.word();
    } else if constexpr (std::is_same_v<T, Vec3>) {
        return r.fixed<Vec3, 3>("a vector of 3 numbers (x y z)");
    } else if constexpr (std::is_same_v<T, SymmTensor>) {
        return r.fixed<SymmTensor, 6>("a symmetric tensor of 6 numbers (xx xy xz yy yz zz)");
    } else if constexpr (std::is_same_v<T, std::vector<double>>) {
        return r.template list<double>("of numbers like (1 2 3), N(...) or N{v}", [&](std::size_t& i) {
            if (!t[i].isNumber()) r.failAt(i, "a number (list element)");
            return t[i++].number;
        });
    } else if constexpr (std::is_same_v<T, std::vector<int>>) {
        return integerList<int>(r);
    } else if constexpr (std::is_same_v<T, std::vector<long>>) {
        return integerList<long>(r);
    } else if constexpr (std::is_same_v<T, std::vector<std::string>>) {
        return r.template list<std::string>("of words like (a b \"c d\"), N(...) or N{w}", [&](std::size_t& i) {
            if (t[i].kind == Token::Kind::punct) r.failAt(i, "a word or a quoted string (list element)");
            return t[i++].text;
        });
    } else {
        static_assert(std::is_same_v<T, std::vector<Vec3>>, "unsupported type for Dictionary::get");
        return r.template list<Vec3>("of vectors like ((0 0 0) (1 0 0)), N(...) or N{(x y z)}", [&](std::size_t& i) {
            double v[3];
            r.numbers(i, v, 3, "a vector of 3 numbers (x y z) (list element)");
            return Vec3(v[0], v[1], v[2]);
        });
    }
}

template <class T> T Dictionary::getOrDefault(const std::string& key, const T& deflt) const {
    return found(key) ? get<T>(key) : deflt;
}

template double Dictionary::get<double>(const std::string&) const;
template int Dictionary::get<int>(const std::string&) const;
template long Dictionary::get<long>(const std::string&) const;
template bool Dictionary::get<bool>(const std::string&) const;
template std::string Dictionary::get<std::string>(const std::string&) const;
template Vec3 Dictionary::get<Vec3>(const std::string&) const;
template SymmTensor Dictionary::get<SymmTensor>(const std::string&) const;
template std::vector<double> Dictionary::get<std::vector<double>>(const std::string&) const;
template std::vector<int> Dictionary::get<std::vector<int>>(const std::string&) const;
template std::vector<long> Dictionary::get<std::vector<long>>(const std::string&) const;
template std::vector<std::string> Dictionary::get<std::vector<std::string>>(const std::string&) const;
template std::vector<Vec3> Dictionary::get<std::vector<Vec3>>(const std::string&) const;

template double Dictionary::getOrDefault<double>(const std::string&, const double&) const;
template int Dictionary::getOrDefault<int>(const std::string&, const int&) const;
template long Dictionary::getOrDefault<long>(const std::string&, const long&) const;
template bool Dictionary::getOrDefault<bool>(const std::string&, const bool&) const;
template std::string Dictionary::getOrDefault<std::string>(const std::string&, const std::string&) const;
template Vec3 Dictionary::getOrDefault<Vec3>(const std::string&, const Vec3&) const;
template SymmTensor Dictionary::getOrDefault<SymmTensor>(const std::string&, const SymmTensor&) const;
template std::vector<double> Dictionary::getOrDefault<std::vector<double>>(const std::string&,
                                                                           const std::vector<double>&) const;
template std::vector<int> Dictionary::getOrDefault<std::vector<int>>(const std::string&, const std::vector<int>&) const;
template std::vector<long> Dictionary::getOrDefault<std::vector<long>>(const std::string&,
                                                                       const std::vector<long>&) const;
template std::vector<std::string>
Dictionary::getOrDefault<std::vector<std::string>>(const std::string&, const std::vector<std::string>&) const;
template std::vector<Vec3> Dictionary::getOrDefault<std::vector<Vec3>>(const std::string&,
                                                                       const std::vector<Vec3>&) const;

} // namespace sgf
