/*---------------------------------------------------------------------------*\
Description
    Implementation of FoamFile.H: header writer, number formatting and the
    minimal list reader (no dependency on core/dictionary).
\*---------------------------------------------------------------------------*/
#include "io/FoamFile.H"

#include "core/error/Error.H"

#include <cctype>
#include <charconv>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <algorithm>

namespace fs = std::filesystem;

namespace sgf {

// ----------------------------------------------------------------- writing

std::string foamFileHeader(const std::string& className, const std::string& location, const std::string& object,
                           bool binary, const std::string& note) {
    std::string h = "/*--------------------------------*- C++ -*----------------------------------*\\\n"
                    "| sphGeoFoam: smoothed particle hydrodynamics for soils, OpenFOAM-style      |\n"
                    "\\*---------------------------------------------------------------------------*/\n"
                    "FoamFile\n{\n"
                    "    version     2.0;\n";
    h += binary ? "    format      binary;\n" : "    format      ascii;\n";
    h += "    arch        \"LSB;label=32;scalar=64\";\n";
    h += "    class       " + className + ";\n";
    if (!note.empty()) h += "    note        \"" + note + "\";\n";
    if (!location.empty()) h += "    location    \"" + location + "\";\n";
    h += "    object      " + object + ";\n}\n";
    h += "// * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * * //\n\n";
    return h;
}

const char* foamFileFooter() {
    return "\n// ************************************************************************* //\n";
}

void appendScalar(std::string& out, double v, int precision) {
    char buf[64];
    const auto r = std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, precision < 1 ? 1 : precision);
    out.append(buf, r.ptr);
}

void appendLabel(std::string& out, long v) {
    char buf[24];
    const auto r = std::to_chars(buf, buf + sizeof buf, v);
    out.append(buf, r.ptr);
}

// ----------------------------------------------------------------- reading

namespace {

std::string slurp(const fs::path& file, std::size_t maxBytes = std::string::npos) {
    std::ifstream in(file, std::ios::binary);
    if (!in) throw InputError(file.string() + ": cannot open file");
    std::error_code ec;
    const auto size = fs::file_size(file, ec);
    std::string s;
    const std::size_t want = std::min(ec ? std::size_t(0) : static_cast<std::size_t>(size), maxBytes);
    s.resize(want);
    in.read(s.data(), static_cast<std::streamsize>(want));
    s.resize(static_cast<std::size_t>(in.gcount()));
    char buf[1 << 16]; // size unknown, or the file grew meanwhile
    while (in && s.size() < maxBytes) {
        in.read(buf, static_cast<std::streamsize>(std::min(sizeof buf, maxBytes - s.size())));
        if (in.gcount() <= 0) break;
        s.append(buf, static_cast<std::size_t>(in.gcount()));
    }
    if (in.bad()) throw InputError(file.string() + ": read error");
    return s;
}

bool isDelim(char c) { return std::isspace(static_cast<unsigned char>(c)) || std::strchr("(){};\"/", c) != nullptr; }

} // namespace

FoamFileReader::FoamFileReader(const fs::path& file) : buf_(slurp(file)), name_(file.string()) { parseHeader(); }

FoamFileReader::FoamFileReader(std::string contents, std::string name)
    : buf_(std::move(contents)), name_(std::move(name)) {
    parseHeader();
}

void FoamFileReader::fail(const std::string& msg) const {
    if (hdr_.binary() && bodyStart_ > 0 && pos_ >= bodyStart_)
        throw InputError(name_ + ": byte " + std::to_string(pos_) + ": " + msg);
    throw InputError(name_ + ":" + std::to_string(line_) + ": " + msg);
}

void FoamFileReader::skipWs() {
    while (pos_ < buf_.size()) {
        const char c = buf_[pos_];
        if (c == '\n') {
            ++line_;
            ++pos_;
        } else if (std::isspace(static_cast<unsigned char>(c)))
            ++pos_;
        else if (c == '/' && pos_ + 1 < buf_.size() && buf_[pos_ + 1] == '/') {
            while (pos_ < buf_.size() && buf_[pos_] != '\n') ++pos_;
        } else if (c == '/' && pos_ + 1 < buf_.size() && buf_[pos_ + 1] == '*') {
            const auto e = buf_.find("*/", pos_ + 2);
            if (e == std::string::npos) fail("unterminated /* comment");
            for (std::size_t i = pos_; i < e; ++i) line_ += buf_[i] == '\n';
            pos_ = e + 2;
        } else
            break;
    }
}

int FoamFileReader::peek() {
    skipWs();
    return pos_ < buf_.size() ? static_cast<unsigned char>(buf_[pos_]) : -1;
}

void FoamFileReader::expect(char c) {
    const int p = peek();
    if (p != static_cast<unsigned char>(c)) {
        std::string found = p < 0 ? std::string("end of file") : "'" + std::string(1, char(p)) + "'";
        fail(std::string("expected '") + c + "', found " + found);
    }
    ++pos_;
}

std::string FoamFileReader::readWord() {
    skipWs();
    if (pos_ >= buf_.size()) fail("unexpected end of file");
    if (buf_[pos_] == '"') {
        const auto e = buf_.find('"', pos_ + 1);
        if (e == std::string::npos) fail("unterminated string");
        std::string s = buf_.substr(pos_ + 1, e - pos_ - 1);
        pos_ = e + 1;
        return s;
    }
    const std::size_t b = pos_;
    while (pos_ < buf_.size() && !isDelim(buf_[pos_])) ++pos_;
    if (pos_ == b) fail(std::string("unexpected '") + buf_[pos_] + "'");
    return buf_.substr(b, pos_ - b);
}

void FoamFileReader::parseHeader() {
    if (readWord() != "FoamFile") fail("expected a 'FoamFile' header");
    expect('{');
    while (peek() != '}') {
        if (peek() < 0) fail("unterminated FoamFile header");
        const std::string key = readWord();
        std::string val;
        while (peek() != ';') {
            if (peek() < 0 || peek() == '}') fail("missing ';' after '" + key + "' in FoamFile header");
            if (!val.empty()) val += ' ';
            val += readWord();
        }
        ++pos_;
        hdr_.entries[key] = val;
    }
    ++pos_;
    auto get = [&](const char* k) {
        auto it = hdr_.entries.find(k);
        return it == hdr_.entries.end() ? std::string() : it->second;
    };
    if (!get("format").empty()) hdr_.format = get("format");
    if (hdr_.format != "ascii" && hdr_.format != "binary") fail("unknown format '" + hdr_.format + "'");
    hdr_.className = get("class");
    hdr_.object = get("object");
    hdr_.location = get("location");
    const std::string arch = get("arch");
    if (arch.find("MSB") != std::string::npos && hdr_.binary()) fail("big-endian (MSB) binary files are not supported");
    auto bits = [&](const char* key, int def) {
        const auto p = arch.find(key);
        if (p == std::string::npos) return def;
        const int b = std::atoi(arch.c_str() + p + std::strlen(key));
        if (b != 32 && b != 64) fail("unsupported arch '" + arch + "'");
        return b / 8;
    };
    hdr_.labelBytes = bits("label=", 4);
    hdr_.scalarBytes = bits("scalar=", 8);
    bodyStart_ = pos_;
}

std::string FoamFileReader::numberToken() {
    skipWs();
    const std::size_t b = pos_;
    while (pos_ < buf_.size() && !isDelim(buf_[pos_])) ++pos_;
    if (pos_ == b) {
        if (pos_ >= buf_.size()) fail("expected a number, found end of file");
        fail(std::string("expected a number, found '") + buf_[pos_] + "'");
    }
    return buf_.substr(b, pos_ - b);
}

long FoamFileReader::readLabel() {
    const std::string t = numberToken();
    long v = 0;
    const auto r = std::from_chars(t.data(), t.data() + t.size(), v);
    if (r.ec != std::errc() || r.ptr != t.data() + t.size()) fail("expected an integer, found '" + t + "'");
    return v;
}

double FoamFileReader::readScalar() {
    const std::string t = numberToken();
    const char* b = t.data() + (t[0] == '+' ? 1 : 0);
    double v = 0;
    const auto r = std::from_chars(b, t.data() + t.size(), v);
    if (r.ec == std::errc::result_out_of_range) { // denormal/overflow: let strtod decide
        v = std::strtod(t.c_str(), nullptr);
    } else if (r.ec != std::errc() || r.ptr != t.data() + t.size()) {
        fail("expected a number, found '" + t + "'");
    }
    return v;
}

void FoamFileReader::readRaw(void* dst, std::size_t n) {
    if (buf_.size() - pos_ < n) {
        fail("binary data truncated: need " + std::to_string(n) + " bytes, " + std::to_string(buf_.size() - pos_) +
             " left");
    }
    std::memcpy(dst, buf_.data() + pos_, n);
    pos_ += n;
}

double FoamFileReader::rawScalar() {
    if (hdr_.scalarBytes == 8) {
        double d;
        readRaw(&d, 8);
        return d;
    }
    float f;
    readRaw(&f, 4);
    return f;
}

long FoamFileReader::rawLabel() {
    if (hdr_.labelBytes == 8) {
        std::int64_t l;
        readRaw(&l, 8);
        return static_cast<long>(l);
    }
    std::int32_t l;
    readRaw(&l, 4);
    return l;
}

void FoamFileReader::expectEnd() {
    if (peek() >= 0) fail(std::string("unexpected '") + buf_[pos_] + "' after the list");
}

template <class T, class One> std::vector<T> FoamFileReader::readList(One one) {
    pos_ = bodyStart_;
    const long n = readLabel();
    if (n < 0) fail("negative list size " + std::to_string(n));
    std::vector<T> out;
    const int c = peek();
    if (c == '{') { // uniform N{v}
        ++pos_;
        const T v = one();
        expect('}');
        out.assign(static_cast<std::size_t>(n), v);
    } else if (n == 0 && c != '(') { // binary OpenFOAM writes a bare "0"
    } else {
        expect('(');
        if (static_cast<std::size_t>(n) > buf_.size()) fail("list size too large");
        out.reserve(static_cast<std::size_t>(n));
        for (long i = 0; i < n; ++i) {
            if (!binary() && peek() == ')')
                fail("list declares " + std::to_string(n) + " entries, found " + std::to_string(i));
            out.push_back(one());
        }
        if (peek() != ')') fail("list longer than its declared size " + std::to_string(n));
        ++pos_;
    }
    expectEnd();
    return out;
}

std::vector<long> FoamFileReader::readLabelList() {
    return readList<long>([this] { return binary() ? rawLabel() : readLabel(); });
}

std::vector<double> FoamFileReader::readScalarList() {
    return readList<double>([this] { return binary() ? rawScalar() : readScalar(); });
}

std::vector<Vec3> FoamFileReader::readVectorList() {
    return readList<Vec3>([this] {
        Vec3 v;
        if (binary()) {
            for (int k = 0; k < 3; ++k) v[k] = rawScalar();
        } else {
            expect('(');
            for (int k = 0; k < 3; ++k) v[k] = readScalar();
            expect(')');
        }
        return v;
    });
}

std::vector<SymmTensor> FoamFileReader::readSymmTensorList() {
    return readList<SymmTensor>([this] {
        double c[6];
        if (binary()) {
            for (double& x : c) x = rawScalar();
        } else {
            expect('(');
            for (double& x : c) x = readScalar();
            expect(')');
        }
        return SymmTensor(c[0], c[1], c[2], c[3], c[4], c[5]);
    });
}

std::vector<Vec3> FoamFileReader::readPositionsList() {
    return readList<Vec3>([this] {
        Vec3 v;
        expect('(');
        if (binary()) {
            for (int k = 0; k < 3; ++k) v[k] = rawScalar();
            (void)rawLabel(); // celli
            expect(')');
        } else {
            for (int k = 0; k < 3; ++k) v[k] = readScalar();
            expect(')');
            (void)readLabel(); // celli
            for (int c = peek(); c >= 0 && c != '(' && c != ')'; c = peek())
                (void)numberToken(); // older formats: facei stepFraction ...
        }
        return v;
    });
}

FoamHeader readFoamHeader(const fs::path& file) {
    std::string s = slurp(file, 1 << 16);
    return FoamFileReader(std::move(s), file.string()).header();
}

} // namespace sgf
