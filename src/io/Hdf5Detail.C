/*---------------------------------------------------------------------------*\
Description
    Implementation of Hdf5Detail.H.
\*---------------------------------------------------------------------------*/
#include "io/Hdf5Detail.H"

#include "core/error/Error.H"

#include <algorithm>
#include <cstdlib>

namespace sgf {
namespace h5 {

Handle fileAccess() {
    Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
#if H5_VERSION_GE(1, 10, 7)
    H5Pset_file_locking(fapl, false, true);
#endif
    return fapl;
}

std::vector<std::string> linkNames(hid_t g) {
    H5G_info_t info;
    if (H5Gget_info(g, &info) < 0) throw InputError("HDF5: cannot query group");
    std::vector<std::string> out;
    for (int pass = 0; pass < 2 && out.size() != info.nlinks; ++pass) {
        out.clear();
        const H5_index_t idx = pass == 0 ? H5_INDEX_CRT_ORDER : H5_INDEX_NAME;
        for (hsize_t i = 0; i < info.nlinks; ++i) {
            const ssize_t n = H5Lget_name_by_idx(g, ".", idx, H5_ITER_INC, i, nullptr, 0, H5P_DEFAULT);
            if (n < 0) break; // creation order not tracked: try by name
            std::string s(static_cast<std::size_t>(n) + 1, '\0');
            H5Lget_name_by_idx(g, ".", idx, H5_ITER_INC, i, s.data(), s.size(), H5P_DEFAULT);
            s.resize(static_cast<std::size_t>(n));
            out.push_back(std::move(s));
        }
    }
    if (out.size() != info.nlinks) throw InputError("HDF5: cannot list group members");
    return out;
}

static H5I_type_t objectType(hid_t g, const std::string& name) {
    if (H5Lexists(g, name.c_str(), H5P_DEFAULT) <= 0) return H5I_BADID;
    Handle o(H5Oopen(g, name.c_str(), H5P_DEFAULT), H5Oclose);
    return o.valid() ? H5Iget_type(o) : H5I_BADID;
}

bool isGroup(hid_t g, const std::string& name) { return objectType(g, name) == H5I_GROUP; }
bool isDataset(hid_t g, const std::string& name) { return objectType(g, name) == H5I_DATASET; }

double readDoubleAttr(hid_t obj, const char* name) {
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    double v = 0;
    if (!a.valid() || H5Aread(a, H5T_NATIVE_DOUBLE, &v) < 0)
        throw InputError(std::string("HDF5: cannot read attribute '") + name + "'");
    return v;
}

std::string readStringAttr(hid_t obj, const char* name) {
    if (H5Aexists(obj, name) <= 0) return {};
    Handle a(H5Aopen(obj, name, H5P_DEFAULT), H5Aclose);
    Handle ft(H5Aget_type(a), H5Tclose);
    if (!ft.valid() || H5Tget_class(ft) != H5T_STRING)
        throw InputError(std::string("HDF5: attribute '") + name + "' is not a string");
    if (H5Tis_variable_str(ft) > 0) {
        Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
        H5Tset_size(mt, H5T_VARIABLE);
        char* p = nullptr;
        if (H5Aread(a, mt, &p) < 0) throw InputError(std::string("HDF5: cannot read '") + name + "'");
        std::string s = p ? p : "";
        H5free_memory(p);
        return s;
    }
    const std::size_t n = H5Tget_size(ft);
    Handle mt(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(mt, n + 1);
    H5Tset_strpad(mt, H5T_STR_NULLTERM);
    std::string s(n + 1, '\0');
    if (H5Aread(a, mt, s.data()) < 0) throw InputError(std::string("HDF5: cannot read '") + name + "'");
    s.resize(std::char_traits<char>::length(s.c_str()));
    return s;
}

void writeDoubleAttr(hid_t obj, const char* name, double v) {
    Handle sp(H5Screate(H5S_SCALAR), H5Sclose);
    Handle a(H5Acreate2(obj, name, H5T_IEEE_F64LE, sp, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    if (!a.valid() || H5Awrite(a, H5T_NATIVE_DOUBLE, &v) < 0)
        throw RunError(std::string("HDF5: cannot write attribute '") + name + "'");
}

void writeStringAttr(hid_t obj, const char* name, const std::string& v) {
    Handle sp(H5Screate(H5S_SCALAR), H5Sclose);
    Handle t(H5Tcopy(H5T_C_S1), H5Tclose);
    H5Tset_size(t, v.empty() ? 1 : v.size());
    H5Tset_strpad(t, H5T_STR_NULLPAD);
    Handle a(H5Acreate2(obj, name, t, sp, H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
    const std::string buf = v.empty() ? std::string(1, '\0') : v;
    if (!a.valid() || H5Awrite(a, t, buf.data()) < 0)
        throw RunError(std::string("HDF5: cannot write attribute '") + name + "'");
}

std::vector<TimeGroup> timeGroups(hid_t file) {
    std::vector<TimeGroup> out;
    for (const std::string& n : linkNames(file)) {
        if (n.size() < 2 || n[0] != 't') continue;
        char* end = nullptr;
        const long idx = std::strtol(n.c_str() + 1, &end, 10);
        if (*end != '\0' || idx < 0 || !isGroup(file, n)) continue;
        Handle g(H5Gopen2(file, n.c_str(), H5P_DEFAULT), H5Gclose);
        if (!g.valid() || H5Aexists(g, "time") <= 0) continue;
        TimeGroup t;
        t.group = n;
        t.index = idx;
        t.time = readDoubleAttr(g, "time");
        t.timeName = readStringAttr(g, "timeName");
        if (t.timeName.empty()) t.timeName = n;
        out.push_back(std::move(t));
    }
    std::sort(out.begin(), out.end(), [](const TimeGroup& a, const TimeGroup& b) {
        return a.time < b.time || (a.time == b.time && a.index < b.index);
    });
    return out;
}

DatasetInfo datasetInfo(hid_t g, const std::string& name) {
    DatasetInfo d;
    d.name = name;
    Handle ds(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (!ds.valid()) throw InputError("HDF5: cannot open dataset '" + name + "'");
    Handle sp(H5Dget_space(ds), H5Sclose);
    Handle ty(H5Dget_type(ds), H5Tclose);
    const int rank = H5Sget_simple_extent_ndims(sp);
    hsize_t dims[2] = {0, 0};
    if (rank < 1 || rank > 2) return d;
    H5Sget_simple_extent_dims(sp, dims, nullptr);
    d.rows = dims[0];
    const H5T_class_t cls = H5Tget_class(ty);
    if (cls == H5T_INTEGER && rank == 1)
        d.kind = Kind::label;
    else if (cls == H5T_FLOAT && rank == 1)
        d.kind = Kind::scalar;
    else if (cls == H5T_FLOAT && dims[1] == 3)
        d.kind = Kind::vector;
    else if (cls == H5T_FLOAT && dims[1] == 6)
        d.kind = Kind::symmTensor;
    return d;
}

CloudInfo cloudInfo(hid_t timeGroup, const std::string& cloud) {
    CloudInfo c;
    c.name = cloud;
    Handle g(H5Gopen2(timeGroup, cloud.c_str(), H5P_DEFAULT), H5Gclose);
    if (!g.valid()) throw InputError("HDF5: cannot open cloud group '" + cloud + "'");
    if (!isDataset(g, "positions")) throw InputError("HDF5: cloud '" + cloud + "' has no positions");
    const DatasetInfo p = datasetInfo(g, "positions");
    if (p.kind != Kind::vector) throw InputError("HDF5: cloud '" + cloud + "': positions is not N x 3");
    c.size = p.rows;
    for (const std::string& n : linkNames(g)) {
        if (n == "positions" || !isDataset(g, n)) continue;
        c.fields.push_back(datasetInfo(g, n));
    }
    return c;
}

} // namespace h5
} // namespace sgf
