#pragma once
/*---------------------------------------------------------------------------*\
Description
    The on-disk view of one particle cloud at one time: positions and named
    fields of four kinds, in a fixed order. Writers (OpenFOAM lagrangian
    ascii/binary, HDF5+XDMF) and readers (restart, probeHistories) speak it.
\*---------------------------------------------------------------------------*/
#include "core/error/Error.H"
#include "core/primitives/Vec3.H"

#include <string>
#include <utility>
#include <vector>

namespace sgf {

struct CloudData {
    std::string name; ///< cloud name, e.g. "soil"; folder lagrangian/<name>
    std::vector<Vec3> positions;
    std::vector<std::pair<std::string, std::vector<long>>> labelFields;
    std::vector<std::pair<std::string, std::vector<double>>> scalarFields;
    std::vector<std::pair<std::string, std::vector<Vec3>>> vectorFields;
    std::vector<std::pair<std::string, std::vector<SymmTensor>>> symmTensorFields;

    std::size_t size() const { return positions.size(); }

    const std::vector<long>* findLabel(const std::string& n) const { return find(labelFields, n); }
    const std::vector<double>* findScalar(const std::string& n) const { return find(scalarFields, n); }
    const std::vector<Vec3>* findVector(const std::string& n) const { return find(vectorFields, n); }
    const std::vector<SymmTensor>* findSymmTensor(const std::string& n) const { return find(symmTensorFields, n); }

private:
    template <class V> static const typename V::value_type::second_type* find(const V& v, const std::string& n) {
        for (const auto& p : v)
            if (p.first == n) return &p.second;
        return nullptr;
    }
};

/// The particles `pick` of c (in that order), every field.
inline CloudData subset(const CloudData& c, const std::vector<std::size_t>& pick) {
    CloudData s;
    s.name = c.name;
    auto take = [&](const auto& from, auto& to) {
        to.clear();
        for (const auto& [name, v] : from) {
            to.push_back({name, {}});
            for (std::size_t k : pick) to.back().second.push_back(v[k]);
        }
    };
    for (std::size_t k : pick) s.positions.push_back(c.positions[k]);
    take(c.labelFields, s.labelFields);
    take(c.scalarFields, s.scalarFields);
    take(c.vectorFields, s.vectorFields);
    take(c.symmTensorFields, s.symmTensorFields);
    return s;
}

/// The field `p` of `what` with n values, or an InputError saying it is missing or of the wrong length.
template <class T> const std::vector<T>& requireField(const std::vector<T>* p, std::size_t n, const std::string& what) {
    if (!p) throw InputError("cloud field '" + what + "' is missing");
    if (p->size() != n)
        throw InputError("cloud field '" + what + "' has " + std::to_string(p->size()) + " values, expected " +
                         std::to_string(n));
    return *p;
}

} // namespace sgf
