// #eval arithmetic: + - * / % ^, parentheses, unary minus, math functions and pi.
#include "core/dictionary/DictionaryDetail.H"

#include <cctype>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>

namespace sgf::dictionaryDetail {

namespace {

constexpr double kPi = 3.14159265358979323846;

struct Function {
    int minArgs, maxArgs; // maxArgs < 0: any number
    std::function<double(const std::vector<double>&)> f;
};

const std::map<std::string, Function>& functions() {
    using V = const std::vector<double>&;
    auto f1 = [](double (*fn)(double)) { return Function{1, 1, [fn](V a) { return fn(a[0]); }}; };
    static const std::map<std::string, Function> table = {
        {"sin", f1(std::sin)},
        {"cos", f1(std::cos)},
        {"tan", f1(std::tan)},
        {"asin", f1(std::asin)},
        {"acos", f1(std::acos)},
        {"atan", f1(std::atan)},
        {"sinh", f1(std::sinh)},
        {"cosh", f1(std::cosh)},
        {"tanh", f1(std::tanh)},
        {"sqrt", f1(std::sqrt)},
        {"cbrt", f1(std::cbrt)},
        {"exp", f1(std::exp)},
        {"log", f1(std::log)},
        {"log10", f1(std::log10)},
        {"abs", f1(std::fabs)},
        {"mag", f1(std::fabs)},
        {"floor", f1(std::floor)},
        {"ceil", f1(std::ceil)},
        {"round", f1(std::round)},
        {"sqr", {1, 1, [](V a) { return a[0] * a[0]; }}},
        {"sign", {1, 1, [](V a) { return a[0] < 0 ? -1.0 : 1.0; }}},
        {"atan2", {2, 2, [](V a) { return std::atan2(a[0], a[1]); }}},
        {"pow", {2, 2, [](V a) { return std::pow(a[0], a[1]); }}},
        {"hypot", {2, 2, [](V a) { return std::hypot(a[0], a[1]); }}},
        {"min",
         {1, -1,
          [](V a) {
              double m = a[0];
              for (double x : a) m = std::fmin(m, x);
              return m;
          }}},
        {"max",
         {1, -1,
          [](V a) {
              double m = a[0];
              for (double x : a) m = std::fmax(m, x);
              return m;
          }}},
        {"pi", {0, 0, [](V) { return kPi; }}},
        // degToRad() alone is the factor pi/180 (as in OpenFOAM); degToRad(x) converts x
        {"degToRad", {0, 1, [](V a) { return (a.empty() ? 1.0 : a[0]) * kPi / 180.0; }}},
        {"radToDeg", {0, 1, [](V a) { return (a.empty() ? 1.0 : a[0]) * 180.0 / kPi; }}},
    };
    return table;
}

class ExprParser {
public:
    ExprParser(const std::string& s, const SourcePos& pos) : s_(s), pos_(pos) {}

    double run() {
        ws();
        if (i_ >= s_.size()) fail("empty expression");
        const double v = expr();
        ws();
        if (i_ < s_.size()) fail(std::string("unexpected '") + s_[i_] + "'");
        if (!std::isfinite(v)) fail("the result is not a finite number (division by zero or a domain error?)", false);
        return v;
    }

private:
    const std::string& s_;
    const SourcePos& pos_;
    std::size_t i_ = 0;
    int depth_ = 0; ///< recursion depth of unary(), through which every nesting passes

    [[noreturn]] void fail(const std::string& msg, bool showColumn = true) const {
        std::string r = pos_.str() + ": #eval: " + msg;
        if (showColumn) r += " at column " + std::to_string(i_ + 1);
        throw InputError(r + " of '" + shorten(s_, 200) + "'");
    }
    void ws() {
        while (i_ < s_.size() && std::isspace(static_cast<unsigned char>(s_[i_]))) ++i_;
    }
    char cur() {
        ws();
        return i_ < s_.size() ? s_[i_] : '\0';
    }
    void expect(char c) {
        if (cur() != c) fail(std::string("expected '") + c + "'");
        ++i_;
    }

    double expr() {
        double v = term();
        for (;;) {
            const char c = cur();
            if (c == '+') {
                ++i_;
                v += term();
            } else if (c == '-') {
                ++i_;
                v -= term();
            } else
                return v;
        }
    }
    double term() {
        double v = unary();
        for (;;) {
            const char c = cur();
            if (c == '*') {
                ++i_;
                v *= unary();
            } else if (c == '/') {
                ++i_;
                v /= unary();
            } else if (c == '%') {
                ++i_;
                v = std::fmod(v, unary());
            } else
                return v;
        }
    }
    double unary() {
        struct Depth {
            int& d;
            ~Depth() { --d; }
        } guard{++depth_};
        if (depth_ > kMaxNesting)
            fail("nested more than " + std::to_string(kMaxNesting) + " levels deep (parentheses, signs, powers)");
        const char c = cur();
        if (c == '-') {
            ++i_;
            return -unary();
        }
        if (c == '+') {
            ++i_;
            return unary();
        }
        return power();
    }
    double power() {
        const double b = primary();
        if (cur() == '^') {
            ++i_;
            return std::pow(b, unary()); // right-associative, -2^2 = -4
        }
        return b;
    }
    double primary() {
        const char c = cur();
        if (c == '(') {
            ++i_;
            const double v = expr();
            expect(')');
            return v;
        }
        if (std::isdigit(static_cast<unsigned char>(c)) || c == '.') {
            const char* begin = s_.c_str() + i_;
            char* end = nullptr;
            const double v = std::strtod(begin, &end);
            if (end == begin) fail("malformed number");
            i_ += static_cast<std::size_t>(end - begin);
            return v;
        }
        if (std::isalpha(static_cast<unsigned char>(c)) || c == '_') {
            const std::size_t start = i_;
            while (i_ < s_.size() && (std::isalnum(static_cast<unsigned char>(s_[i_])) || s_[i_] == '_')) ++i_;
            return call(s_.substr(start, i_ - start), start);
        }
        if (c == '\0') fail("unexpected end of expression (expected a number, '(' or a function)");
        if (c == '$') fail("'$' here: use ${a/b} for scoped names inside #eval");
        fail(std::string("unexpected '") + c + "' (expected a number, '(' or a function)");
    }
    double call(const std::string& name, std::size_t start) {
        const auto& table = functions();
        const auto it = table.find(name);
        if (it == table.end()) {
            std::vector<std::string> names;
            for (const auto& kv : table) names.push_back(kv.first);
            const std::string best = closestMatch(name, names);
            i_ = start;
            fail("unknown function or constant '" + name + "'" +
                 (best.empty() ? "" : " (did you mean '" + best + "'?)") + "; known: " + listNames(names));
        }
        std::vector<double> args;
        if (cur() == '(') {
            ++i_;
            if (cur() != ')') {
                args.push_back(expr());
                while (cur() == ',') {
                    ++i_;
                    args.push_back(expr());
                }
            }
            expect(')');
        } else if (name != "pi") {
            fail("'" + name + "' is a function: write " + name + "(...)");
        }
        const Function& f = it->second;
        const int n = static_cast<int>(args.size());
        if (n < f.minArgs || (f.maxArgs >= 0 && n > f.maxArgs)) {
            std::string want = f.minArgs == f.maxArgs ? std::to_string(f.minArgs)
                : f.maxArgs < 0                       ? "at least " + std::to_string(f.minArgs)
                                                      : std::to_string(f.minArgs) + " or " + std::to_string(f.maxArgs);
            i_ = start;
            fail("'" + name + "' takes " + want + " argument(s), found " + std::to_string(n));
        }
        return f.f(args);
    }
};

} // namespace

double evaluate(const std::string& expr, const SourcePos& pos) { return ExprParser(expr, pos).run(); }

} // namespace sgf::dictionaryDetail
