#pragma once
/*---------------------------------------------------------------------------*\
Description
    Low-level OpenFOAM file format pieces for the io library, independent of
    core/dictionary: the banner + FoamFile header writer, number formatting
    (%.*g semantics, so precision 17 round-trips doubles exactly), and a
    minimal reader for field-like files: FoamFile header, then one list
    `N ( ... )` or `N{v}`, ascii or binary (format/arch from the header).

    Binary lists are `N\n(` raw bytes `)`; OpenFOAM's binary lagrangian
    `positions` are per particle `(` 3 doubles + label `)` `\n`
    (see docs/fileFormats.md).

    Errors are sgf::InputError "file:line: message" (ascii) or
    "file: byte N: message" (inside binary data).
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

namespace sgf {

// ----------------------------------------------------------------- writing

/// Banner, `FoamFile { version format arch class [note] location object }` and
/// the separator line. `binary` selects `format binary;`; arch is always
/// "LSB;label=32;scalar=64".
std::string foamFileHeader(const std::string& className, const std::string& location, const std::string& object,
                           bool binary = false, const std::string& note = "");

/// Trailing `// ****` line OpenFOAM puts at the end of every file.
const char* foamFileFooter();

/// Append v as printf("%.*g", precision, v) (precision clamped to >= 1).
void appendScalar(std::string& out, double v, int precision);
void appendLabel(std::string& out, long v);
inline void appendRaw(std::string& out, const void* p, std::size_t n) { out.append(static_cast<const char*>(p), n); }

// ----------------------------------------------------------------- reading

struct FoamHeader {
    std::map<std::string, std::string> entries; ///< raw values, quotes removed
    std::string format = "ascii", className, object, location;
    int labelBytes = 4; ///< from arch "label=32|64"
    int scalarBytes = 8; ///< from arch "scalar=32|64"
    bool binary() const { return format == "binary"; }
};

/// Reads a whole file into memory, parses the FoamFile header, then lets the
/// caller read the body token by token.
class FoamFileReader {
public:
    explicit FoamFileReader(const std::filesystem::path& file);
    /// Parse `contents`; `name` is used in error messages.
    FoamFileReader(std::string contents, std::string name);

    const FoamHeader& header() const { return hdr_; }
    const std::string& name() const { return name_; }
    const std::string& contents() const { return buf_; } ///< the whole file
    std::size_t offset() const { return pos_; } ///< bytes read so far
    bool binary() const { return hdr_.binary(); }

    [[noreturn]] void fail(const std::string& msg) const;

    void skipWs(); ///< whitespace and // /* */ comments
    int peek(); ///< next char after skipWs(), or -1 at end
    void expect(char c); ///< skipWs() then that char, else fail
    long readLabel(); ///< ascii integer
    double readScalar(); ///< ascii number (also inf, nan)
    void readRaw(void* dst, std::size_t n); ///< n raw bytes, no skipping
    double rawScalar(); ///< one scalar of the header's size
    long rawLabel(); ///< one label of the header's size
    void expectEnd(); ///< only whitespace/comments left

    std::vector<long> readLabelList();
    std::vector<double> readScalarList();
    std::vector<Vec3> readVectorList();
    std::vector<SymmTensor> readSymmTensorList();
    /// Cloud `positions` (Cartesian): ascii `(x y z) celli [more labels]`,
    /// binary `(` 3 scalars + label `)`; celli and the rest are dropped.
    std::vector<Vec3> readPositionsList();

private:
    std::string buf_, name_;
    std::size_t pos_ = 0, bodyStart_ = 0;
    int line_ = 1;
    FoamHeader hdr_;

    void parseHeader();
    std::string readWord();
    std::string numberToken();
    template <class T, class One> std::vector<T> readList(One one);
};

/// The header only (stops after `FoamFile { }`); throws InputError if absent.
FoamHeader readFoamHeader(const std::filesystem::path& file);

} // namespace sgf
