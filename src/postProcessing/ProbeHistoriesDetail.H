#pragma once
/*---------------------------------------------------------------------------*\
Description
    Internals of probeHistories (postProcessing/ProbeHistories.H): one written
    time of a cloud in memory (a Frame), and fields resolved by name against a
    cloud (written fields, components, p, q, acceleration) and evaluated per
    particle.
\*---------------------------------------------------------------------------*/
#include "io/CloudData.H"
#include "postProcessing/ProbeHistories.H"

#include <filesystem>
#include <memory>
#include <string>
#include <unordered_map>
#include <vector>

namespace sgf {
namespace probeDetail {

/// One written time of the probed cloud.
struct Frame {
    double time = 0;
    std::string name;
    CloudData cloud;
    double spacing = 0; ///< from cloudProperties; 0 when the time has none
    int dim = 0; ///< 2 or 3; 0 when unknown
    const std::vector<long>* ids = nullptr; ///< origId field, or nullptr (index = id)
    std::unordered_map<long, std::size_t> idIndex;

    /// Index of the particle with origId `id` (or index `id` without origId); -1 if absent.
    long indexOf(long id) const;
    /// origId of particle i (i itself without an origId field).
    long idOf(std::size_t i) const { return ids ? (*ids)[i] : static_cast<long>(i); }
};

/// Read time `name` of `cloud` (held by pointer: `ids` points into `cloud`): foam files if the time folder has them, else
/// the HDF5 file `h5` (may be empty). Geometry from the folder's cloudProperties.
std::unique_ptr<Frame> loadFrame(const std::filesystem::path& caseDir, const std::filesystem::path& h5,
                                 const std::string& cloud, double time, const std::string& name);

enum class Source { label, scalar, vector, symmTensor, positions, p, q, acceleration };

/// A probed field, resolved by name.
struct FieldSpec {
    std::string name; ///< as asked for, e.g. sigma_xy
    Source source = Source::scalar;
    std::string base; ///< the written field it is read from (U for acceleration, sigma for p, q)
    int component = -1; ///< -1 all; 0..5 a component; 6 magnitude
    int nOut = 1; ///< components of the result
    bool integer = false;
};

/// Resolve `name` against the fields of `c`; false if it names nothing there.
bool resolveField(const std::string& name, const CloudData& c, FieldSpec& out);

/// Every name resolveField accepts for `c` (without components), for messages.
std::vector<std::string> availableFields(const CloudData& c);

/// A FieldSpec bound to the data of one frame (and its neighbours for acceleration).
class BoundField {
public:
    BoundField(const FieldSpec& s, const Frame* prev, const Frame& cur, const Frame* next);
    /// False when the field is missing at this frame (values are then nan).
    bool ok() const { return ok_; }
    /// Value at particle i of the current frame (components per FieldSpec::nOut).
    ProbeValue at(std::size_t i) const;

private:
    ProbeValue full(std::size_t i) const;
    Vec3 acceleration(std::size_t i) const;
    const FieldSpec& s_;
    const Frame* prev_;
    const Frame& cur_;
    const Frame* next_;
    bool ok_ = false;
    const std::vector<long>* l_ = nullptr;
    const std::vector<double>* sc_ = nullptr;
    const std::vector<Vec3>* v_ = nullptr;
    const std::vector<SymmTensor>* t_ = nullptr;
    const std::vector<Vec3>* Uprev_ = nullptr;
    const std::vector<Vec3>* Unext_ = nullptr;
};

/// All-nan value.
ProbeValue nanValue();

/// Distance in the probe's metric: x-y only for 2-D clouds.
inline double probeDist2(const Vec3& a, const Vec3& b, int dim) {
    const double dx = a.x - b.x, dy = a.y - b.y, dz = dim == 2 ? 0.0 : a.z - b.z;
    return dx * dx + dy * dy + dz * dz;
}

} // namespace probeDetail
} // namespace sgf
