/*---------------------------------------------------------------------------*\
Description
    Implementation of Hdf5CloudIO.H: writer (create/append/truncate) and
    reader of the per-run HDF5 cloud file. XDMF generation: Hdf5Xdmf.C.
\*---------------------------------------------------------------------------*/
#include "io/Hdf5CloudIO.H"

#include "core/error/Error.H"
#include "io/Hdf5Detail.H"

#include <algorithm>
#include <cmath>
#include <set>

namespace fs = std::filesystem;

namespace sgf {

using h5::Handle;
using h5::Kind;

static_assert(sizeof(Vec3) == 3 * sizeof(double), "Vec3 must be 3 packed doubles");
static_assert(sizeof(SymmTensor) == 6 * sizeof(double), "SymmTensor must be 6 packed doubles");

namespace {

double timeTol(double t) { return 1e-12 * std::max(1.0, std::abs(t)); }

Handle openFile(const fs::path& f, bool write) {
    if (!fs::exists(f)) {
        const std::string m = f.string() + ": no such file";
        if (write) throw RunError(m);
        throw InputError(m);
    }
    const Handle fapl = h5::fileAccess();
    Handle h(H5Fopen(f.c_str(), write ? H5F_ACC_RDWR : H5F_ACC_RDONLY, fapl), H5Fclose);
    if (!h.valid()) {
        const std::string m = f.string() + ": cannot open as an HDF5 file";
        if (write) throw RunError(m);
        throw InputError(m);
    }
    return h;
}

/// Unlink time groups for which drop(time) is true.
template <class Pred> void dropGroups(hid_t file, Pred drop) {
    for (const h5::TimeGroup& t : h5::timeGroups(file))
        if (drop(t.time) && H5Ldelete(file, t.group.c_str(), H5P_DEFAULT) < 0)
            throw RunError("HDF5: cannot delete group '" + t.group + "'");
}

void writeDataset(hid_t g, const std::string& name, hid_t fileType, hid_t memType, hsize_t rows, hsize_t cols,
                  const void* data) {
    const hsize_t dims[2] = {rows, cols};
    Handle sp(H5Screate_simple(cols ? 2 : 1, dims, nullptr), H5Sclose);
    Handle ds(H5Dcreate2(g, name.c_str(), fileType, sp, H5P_DEFAULT, H5P_DEFAULT, H5P_DEFAULT), H5Dclose);
    static const double dummy = 0;
    if (!ds.valid() || H5Dwrite(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, rows ? data : &dummy) < 0)
        throw RunError("HDF5: cannot write dataset '" + name + "'");
}

void writeCloud(hid_t timeGroup, const CloudData& c) {
    Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose);
    H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
    Handle g(H5Gcreate2(timeGroup, c.name.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
    if (!g.valid()) throw RunError("HDF5: cannot create group for cloud '" + c.name + "'");
    const hsize_t n = c.size();
    std::set<std::string> seen{"positions"};
    auto check = [&](const std::string& name, std::size_t len) {
        if (name.empty() || name.find('/') != std::string::npos || name[0] == '.' || !seen.insert(name).second)
            throw RunError("cloud '" + c.name + "': invalid or duplicate field name '" + name + "'");
        if (len != n)
            throw RunError("cloud '" + c.name + "': field '" + name + "' has " + std::to_string(len) + " values for " +
                           std::to_string(n) + " particles");
    };
    writeDataset(g, "positions", H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, c.positions.data());
    for (const auto& [name, v] : c.labelFields) {
        check(name, v.size());
        writeDataset(g, name, H5T_STD_I64LE, H5T_NATIVE_LONG, n, 0, v.data());
    }
    for (const auto& [name, v] : c.scalarFields) {
        check(name, v.size());
        writeDataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 0, v.data());
    }
    for (const auto& [name, v] : c.vectorFields) {
        check(name, v.size());
        writeDataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 3, v.data());
    }
    for (const auto& [name, v] : c.symmTensorFields) {
        check(name, v.size());
        writeDataset(g, name, H5T_IEEE_F64LE, H5T_NATIVE_DOUBLE, n, 6, v.data());
    }
}

/// Make the root dataset `vertexIds` (0, 1, 2, ... int64, growable) at least
/// n long: the XDMF Polyvertex topologies take hyperslabs of it.
void ensureVertexIds(hid_t file, hsize_t n) {
    const char* name = "vertexIds";
    hsize_t have = 0;
    Handle ds;
    if (h5::isDataset(file, name)) {
        ds = Handle(H5Dopen2(file, name, H5P_DEFAULT), H5Dclose);
        have = h5::datasetInfo(file, name).rows;
        if (have >= n) return;
        if (H5Dset_extent(ds, &n) < 0) throw RunError("HDF5: cannot extend 'vertexIds'");
    } else {
        const hsize_t zero = 0, unlimited = H5S_UNLIMITED, chunk = 1 << 15;
        Handle sp(H5Screate_simple(1, &zero, &unlimited), H5Sclose);
        Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
        H5Pset_chunk(dcpl, 1, &chunk);
        ds = Handle(H5Dcreate2(file, name, H5T_STD_I64LE, sp, H5P_DEFAULT, dcpl, H5P_DEFAULT), H5Dclose);
        if (!ds.valid() || H5Dset_extent(ds, &n) < 0) throw RunError("HDF5: cannot create 'vertexIds'");
    }
    std::vector<long> ids(n - have);
    for (hsize_t i = 0; i < ids.size(); ++i) ids[i] = static_cast<long>(have + i);
    const hsize_t count = ids.size();
    Handle fsp(H5Dget_space(ds), H5Sclose);
    Handle msp(H5Screate_simple(1, &count, nullptr), H5Sclose);
    if (H5Sselect_hyperslab(fsp, H5S_SELECT_SET, &have, nullptr, &count, nullptr) < 0 ||
        H5Dwrite(ds, H5T_NATIVE_LONG, msp, fsp, H5P_DEFAULT, ids.data()) < 0)
        throw RunError("HDF5: cannot write 'vertexIds'");
}

template <class T> std::vector<T> readDataset(hid_t g, const std::string& name, hid_t memType, hsize_t rows) {
    std::vector<T> v(rows);
    Handle ds(H5Dopen2(g, name.c_str(), H5P_DEFAULT), H5Dclose);
    if (rows && (!ds.valid() || H5Dread(ds, memType, H5S_ALL, H5S_ALL, H5P_DEFAULT, v.data()) < 0))
        throw InputError("cannot read dataset '" + name + "'");
    return v;
}

const h5::TimeGroup& findTime(const std::vector<h5::TimeGroup>& ts, const std::string& timeName) {
    for (auto it = ts.rbegin(); it != ts.rend(); ++it)
        if (it->timeName == timeName) return *it;
    throw InputError("no time '" + timeName + "'");
}

} // namespace

Hdf5CloudWriter::Hdf5CloudWriter(const fs::path& h5file, bool append, double restartTime)
    : file_(h5file), xmf_(fs::path(h5file).replace_extension(".xmf")) {
    h5::QuietErrors quiet;
    std::error_code ec;
    if (file_.has_parent_path()) fs::create_directories(file_.parent_path(), ec);
    if (!append || !fs::exists(file_)) {
        const Handle fapl = h5::fileAccess();
        Handle f(H5Fcreate(file_.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl), H5Fclose);
        if (!f.valid()) throw RunError(file_.string() + ": cannot create HDF5 file");
    } else if (!std::isnan(restartTime)) {
        Handle f = openFile(file_, true);
        try {
            dropGroups(f, [&](double t) { return t > restartTime + timeTol(restartTime); });
        } catch (const std::exception& e) { throw RunError(file_.string() + ": " + e.what()); }
    } else {
        openFile(file_, true); // check it is an HDF5 file
    }
    writeXdmfForHdf5(file_, xmf_);
}

void Hdf5CloudWriter::write(double time, const std::string& timeName, const std::vector<const CloudData*>& clouds) {
    {
        h5::QuietErrors quiet;
        Handle f = openFile(file_, true);
        std::string group;
        try {
            dropGroups(f, [&](double t) { return t >= time - timeTol(time); });
            long next = 0;
            for (const h5::TimeGroup& t : h5::timeGroups(f)) next = std::max(next, t.index + 1);
            group = "t" + std::to_string(next);
            Handle gcpl(H5Pcreate(H5P_GROUP_CREATE), H5Pclose); // keep the clouds' order
            H5Pset_link_creation_order(gcpl, H5P_CRT_ORDER_TRACKED | H5P_CRT_ORDER_INDEXED);
            Handle g(H5Gcreate2(f, group.c_str(), H5P_DEFAULT, gcpl, H5P_DEFAULT), H5Gclose);
            if (!g.valid()) throw RunError("HDF5: cannot create group '" + group + "'");
            h5::writeDoubleAttr(g, "time", time);
            h5::writeStringAttr(g, "timeName", timeName);
            std::set<std::string> names;
            hsize_t maxN = 1;
            for (const CloudData* c : clouds) maxN = std::max<hsize_t>(maxN, c->size());
            ensureVertexIds(f, maxN);
            for (const CloudData* c : clouds) {
                if (c->name.empty() || c->name.find('/') != std::string::npos || c->name[0] == '.' ||
                    !names.insert(c->name).second)
                    throw RunError("invalid or duplicate cloud name '" + c->name + "'");
                writeCloud(g, *c);
            }
        } catch (const std::exception& e) {
            if (!group.empty() && H5Lexists(f, group.c_str(), H5P_DEFAULT) > 0)
                H5Ldelete(f, group.c_str(), H5P_DEFAULT);
            throw RunError(file_.string() + ": " + e.what());
        }
        if (H5Fflush(f, H5F_SCOPE_GLOBAL) < 0) throw RunError(file_.string() + ": cannot flush");
    }
    writeXdmfForHdf5(file_, xmf_);
}

void Hdf5CloudWriter::truncateAfter(double tEnd) {
    {
        h5::QuietErrors quiet;
        Handle f = openFile(file_, true);
        try {
            dropGroups(f, [&](double t) { return t > tEnd + timeTol(tEnd); });
        } catch (const std::exception& e) { throw RunError(file_.string() + ": " + e.what()); }
    }
    writeXdmfForHdf5(file_, xmf_);
}

std::vector<std::pair<double, std::string>> hdf5ListTimes(const fs::path& h5file) {
    h5::QuietErrors quiet;
    Handle f = openFile(h5file, false);
    std::vector<std::pair<double, std::string>> out;
    try {
        for (const h5::TimeGroup& t : h5::timeGroups(f)) out.emplace_back(t.time, t.timeName);
    } catch (const InputError& e) { throw InputError(h5file.string() + ": " + e.what()); }
    return out;
}

std::vector<std::string> hdf5ListClouds(const fs::path& h5file, const std::string& timeName) {
    h5::QuietErrors quiet;
    Handle f = openFile(h5file, false);
    try {
        const auto ts = h5::timeGroups(f);
        const h5::TimeGroup& t = findTime(ts, timeName);
        Handle g(H5Gopen2(f, t.group.c_str(), H5P_DEFAULT), H5Gclose);
        std::vector<std::string> out;
        for (const std::string& n : h5::linkNames(g))
            if (h5::isGroup(g, n)) out.push_back(n);
        return out;
    } catch (const InputError& e) { throw InputError(h5file.string() + ": " + e.what()); }
}

CloudData hdf5ReadCloud(const fs::path& h5file, const std::string& timeName, const std::string& cloud) {
    h5::QuietErrors quiet;
    Handle f = openFile(h5file, false);
    try {
        const std::vector<h5::TimeGroup> ts = h5::timeGroups(f);
        const h5::TimeGroup& t = findTime(ts, timeName);
        Handle tg(H5Gopen2(f, t.group.c_str(), H5P_DEFAULT), H5Gclose);
        if (!h5::isGroup(tg, cloud)) throw InputError("no cloud '" + cloud + "' at time '" + timeName + "'");
        const h5::CloudInfo info = h5::cloudInfo(tg, cloud);
        Handle g(H5Gopen2(tg, cloud.c_str(), H5P_DEFAULT), H5Gclose);
        CloudData c;
        c.name = cloud;
        c.positions = readDataset<Vec3>(g, "positions", H5T_NATIVE_DOUBLE, info.size);
        for (const h5::DatasetInfo& d : info.fields) {
            if (d.kind == Kind::other) continue;
            if (d.rows != info.size)
                throw InputError("/" + t.group + "/" + cloud + "/" + d.name + " has " + std::to_string(d.rows) +
                                 " rows but positions has " + std::to_string(info.size));
            switch (d.kind) {
            case Kind::label:
                c.labelFields.emplace_back(d.name, readDataset<long>(g, d.name, H5T_NATIVE_LONG, d.rows));
                break;
            case Kind::scalar:
                c.scalarFields.emplace_back(d.name, readDataset<double>(g, d.name, H5T_NATIVE_DOUBLE, d.rows));
                break;
            case Kind::vector:
                c.vectorFields.emplace_back(d.name, readDataset<Vec3>(g, d.name, H5T_NATIVE_DOUBLE, d.rows));
                break;
            case Kind::symmTensor:
                c.symmTensorFields.emplace_back(d.name, readDataset<SymmTensor>(g, d.name, H5T_NATIVE_DOUBLE, d.rows));
                break;
            case Kind::other: break;
            }
        }
        return c;
    } catch (const InputError& e) { throw InputError(h5file.string() + ": " + e.what()); }
}

} // namespace sgf
