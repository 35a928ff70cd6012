#include "parallel/ListRecords.H"

#include "core/error/Error.H"
#include "io/FoamFile.H"

#include <fstream>
#include <sstream>

namespace fs = std::filesystem;

namespace sgf {

namespace {

/// Raw bytes of one element of a binary list of class `cls`, or 0 if the class has no fixed size.
std::size_t binaryElementBytes(const std::string& cls, const FoamHeader& h) {
    const std::size_t s = static_cast<std::size_t>(h.scalarBytes);
    if (cls == "labelField" || cls == "labelList") return static_cast<std::size_t>(h.labelBytes);
    if (cls == "scalarField" || cls == "sphericalTensorField") return s;
    if (cls == "vectorField") return 3 * s;
    if (cls == "symmTensorField") return 6 * s;
    if (cls == "tensorField") return 9 * s;
    return 0;
}

} // namespace

ListRecords ListRecords::read(const fs::path& file) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError("cannot read " + file.string());
    std::ostringstream s;
    s << in.rdbuf();
    return parse(s.str(), file.string());
}

ListRecords ListRecords::parse(std::string contents, const std::string& name) {
    FoamFileReader r(std::move(contents), name);
    ListRecords L;
    L.name_ = name;
    L.className_ = r.header().className;
    const bool positions = L.className_.rfind("Cloud<", 0) == 0;
    if (r.peek() < '0' || r.peek() > '9') r.fail("expected the element count of a list");
    L.countBegin_ = r.offset();
    const long n = r.readLabel();
    L.countEnd_ = r.offset();
    if (r.peek() == '{') r.fail("a uniform list N{v} cannot be split into elements: write the field as a list");
    r.expect('(');
    L.buf_ = r.contents();
    const std::string& b = L.buf_;
    std::size_t c = r.offset();
    if (c < b.size() && b[c] == '\n' && (!r.binary() || positions)) ++c;
    L.elementsBegin_ = c;
    L.elements_.reserve(static_cast<std::size_t>(n));
    auto fail = [&](const std::string& msg) { throw InputError(name + ": byte " + std::to_string(c) + ": " + msg); };
    if (!r.binary()) {
        for (long k = 0; k < n; ++k) {
            const std::size_t nl = b.find('\n', c);
            if (nl == std::string::npos) fail("the file ends inside element " + std::to_string(k));
            const std::size_t f = b.find_first_not_of(" \t\r", c);
            if (f >= nl || b[f] == ')')
                fail("expected " + std::to_string(n) + " elements, one per line; found " + std::to_string(k));
            L.elements_.push_back({c, nl + 1});
            c = nl + 1;
        }
    } else if (positions) {
        const std::size_t raw = 3 * static_cast<std::size_t>(r.header().scalarBytes) + r.header().labelBytes;
        for (long k = 0; k < n; ++k) {
            if (c + raw + 2 > b.size() || b[c] != '(' || b[c + raw + 1] != ')')
                fail("particle " + std::to_string(k) + " is not '(' 3 scalars and a label ')'");
            std::size_t e = c + raw + 2;
            if (e < b.size() && b[e] == '\n') ++e;
            L.elements_.push_back({c, e});
            c = e;
        }
    } else {
        const std::size_t s = binaryElementBytes(L.className_, r.header());
        if (s == 0) fail("cannot split a binary '" + L.className_ + "' into elements");
        if (c + static_cast<std::size_t>(n) * s > b.size()) fail("the file ends inside the list");
        for (long k = 0; k < n; ++k, c += s) L.elements_.push_back({c, c + s});
    }
    L.elementsEnd_ = c;
    const std::size_t close = b.find_first_not_of(" \t\r\n", c);
    if (close == std::string::npos || b[close] != ')') fail("expected ')' after " + std::to_string(n) + " elements");
    return L;
}

std::string ListRecords::head(std::size_t n) const {
    return buf_.substr(0, countBegin_) + std::to_string(n) + buf_.substr(countEnd_, elementsBegin_ - countEnd_);
}

std::string ListRecords::tail() const { return buf_.substr(elementsEnd_); }

std::string ListRecords::assemble(const std::vector<std::size_t>& pick) const {
    std::string s = head(pick.size());
    for (std::size_t k : pick) s.append(buf_, elements_.at(k).first, elements_[k].second - elements_[k].first);
    return s + tail();
}

std::string ListRecords::assemble(const std::vector<const ListRecords*>& parts,
                                  const std::vector<std::pair<std::size_t, std::size_t>>& order) {
    if (parts.empty()) throw RunError("ListRecords::assemble: no files");
    const ListRecords& first = *parts.front();
    std::string s = first.head(order.size());
    for (const auto& [f, k] : order) {
        const ListRecords& p = *parts.at(f);
        s.append(p.buf_, p.elements_.at(k).first, p.elements_[k].second - p.elements_[k].first);
    }
    return s + first.tail();
}

} // namespace sgf
