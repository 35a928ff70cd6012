#pragma once
/*---------------------------------------------------------------------------*\
Description
    Internal helpers of the HDF5 cloud files (Hdf5CloudIO.C, Hdf5Xdmf.C):
    RAII handles, a guard that silences HDF5's error-stack printing (errors
    are thrown as sgf exceptions instead), and a scan of the file layout
    described in Hdf5CloudIO.H. Only the HDF5 C API calls that are the same
    in 1.10, 1.12 and 1.14 are used.
\*---------------------------------------------------------------------------*/
#include <hdf5.h>

#include <string>
#include <vector>

namespace sgf {
namespace h5 {

/// Owns an hid_t and closes it with the matching H5?close.
class Handle {
public:
    using Closer = herr_t (*)(hid_t);
    Handle() = default;
    Handle(hid_t id, Closer c) : id_(id), close_(c) {}
    Handle(const Handle&) = delete;
    Handle& operator=(const Handle&) = delete;
    Handle(Handle&& o) noexcept : id_(o.id_), close_(o.close_) { o.id_ = -1; }
    Handle& operator=(Handle&& o) noexcept {
        if (this != &o) {
            reset();
            id_ = o.id_;
            close_ = o.close_;
            o.id_ = -1;
        }
        return *this;
    }
    ~Handle() { reset(); }
    void reset() {
        if (id_ >= 0 && close_) close_(id_);
        id_ = -1;
    }
    hid_t get() const { return id_; }
    operator hid_t() const { return id_; }
    bool valid() const { return id_ >= 0; }

private:
    hid_t id_ = -1;
    Closer close_ = nullptr;
};

/// Turns HDF5's automatic error printing off for its lifetime.
class QuietErrors {
public:
    QuietErrors() {
        H5Eget_auto2(H5E_DEFAULT, &func_, &data_);
        H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
    }
    ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, func_, data_); }
    QuietErrors(const QuietErrors&) = delete;
    QuietErrors& operator=(const QuietErrors&) = delete;

private:
    H5E_auto2_t func_ = nullptr;
    void* data_ = nullptr;
};

/// File access properties used for every H5Fopen/H5Fcreate: file locking
/// off (HDF5 >= 1.10.7), so a ParaView or h5py session that has the file
/// open does not make the running solver's next write fail.
Handle fileAccess();

enum class Kind { label, scalar, vector, symmTensor, other };

struct DatasetInfo {
    std::string name;
    Kind kind = Kind::other;
    hsize_t rows = 0; ///< first dimension
};

struct CloudInfo {
    std::string name;
    hsize_t size = 0; ///< rows of positions
    std::vector<DatasetInfo> fields; ///< without positions, written order
};

struct TimeGroup {
    std::string group; ///< "t3"
    long index = -1; ///< 3
    double time = 0;
    std::string timeName;
};

/// Names of the links in `g`, in creation order where tracked, else by name.
std::vector<std::string> linkNames(hid_t g);

/// Is `name` in `g` a group (H5I_GROUP) / dataset (H5I_DATASET)?
bool isGroup(hid_t g, const std::string& name);
bool isDataset(hid_t g, const std::string& name);

double readDoubleAttr(hid_t obj, const char* name);
std::string readStringAttr(hid_t obj, const char* name); ///< "" if absent
void writeDoubleAttr(hid_t obj, const char* name, double v);
void writeStringAttr(hid_t obj, const char* name, const std::string& v);

/// All /t<i> groups with a `time` attribute, sorted by time.
std::vector<TimeGroup> timeGroups(hid_t file);

/// Kind and rows of a dataset from its type class, rank and dimensions.
DatasetInfo datasetInfo(hid_t g, const std::string& name);

/// Layout of one cloud group.
CloudInfo cloudInfo(hid_t timeGroup, const std::string& cloud);

} // namespace h5
} // namespace sgf
