#pragma once
/*---------------------------------------------------------------------------*\
Description
    Clouds of a whole run in one HDF5 file (HDF5 C API), with an XDMF3 file
    beside it so that ParaView 5.11 opens the run directly ("Xdmf3 Reader").

    <runName>.h5
        /t<index>                  group per written time, index 0, 1, ...
            @time      double      attribute
            @timeName  string      attribute (the time folder name)
            /<cloud>               group per cloud (link creation order kept)
                positions          N x 3 double
                <label field>      N     int64
                <scalar field>     N     double
                <vector field>     N x 3 double
                <symmTensor field> N x 6 double, xx xy xz yy yz zz
    <runName>.xmf
        one Temporal collection of Polyvertex grids per cloud; attributes
        Scalar / Vector / Tensor6; data referenced as `<runName>.h5:/t<i>/...`
        (relative to the .xmf, so the pair can be moved together).
        Rewritten atomically after every write() from the file's contents.

    The file is opened and closed in each write(): a crash leaves every
    completed time readable.

    Restart: Hdf5CloudWriter(file, true, restartTime) drops groups with
    time > restartTime; every write(t) also replaces groups with time >= t.
    Dropped groups' space is not reclaimed (h5repack does that).

    Note: ParaView's Xdmf3 reader shows Tensor6 components in the stored
    order (xx xy xz yy yz zz); its OpenFOAM reader reorders symmTensors to
    VTK's xx yy zz xy yz xz.

Usage
    sgf::Hdf5CloudWriter w(caseDir / "run.h5", false);
    w.write(0.5, "0.5", {&soil, &water});
    auto times = sgf::hdf5ListTimes(caseDir / "run.h5");
    sgf::CloudData c = sgf::hdf5ReadCloud(caseDir / "run.h5", "0.5", "soil");
\*---------------------------------------------------------------------------*/
#include "io/CloudData.H"

#include <filesystem>
#include <limits>
#include <string>
#include <utility>
#include <vector>

namespace sgf {

class Hdf5CloudWriter {
public:
    /// append = false: create/truncate `h5file`. append = true: continue an
    /// existing file (created if absent); if `restartTime` is given, groups
    /// with a later time are dropped now. Throws RunError.
    Hdf5CloudWriter(const std::filesystem::path& h5file, bool append,
                    double restartTime = std::numeric_limits<double>::quiet_NaN());

    /// Add group /t<next> for `time` (groups with time >= `time` are dropped
    /// first), one sub-group per cloud, then rewrite the .xmf. Throws RunError.
    void write(double time, const std::string& timeName, const std::vector<const CloudData*>& clouds);

    /// Drop every time group with time > t (and rewrite the .xmf).
    void truncateAfter(double t);

    const std::filesystem::path& file() const { return file_; }
    const std::filesystem::path& xdmfFile() const { return xmf_; }

private:
    std::filesystem::path file_, xmf_;
};

/// (time, timeName) of every group in the file, sorted by time. Throws InputError.
std::vector<std::pair<double, std::string>> hdf5ListTimes(const std::filesystem::path& h5file);

/// Cloud names present at `timeName`, in the order written.
std::vector<std::string> hdf5ListClouds(const std::filesystem::path& h5file, const std::string& timeName);

/// Read one cloud at one time; fields classified by type and shape (integer N:
/// label, float N: scalar, N x 3: vector, N x 6: symmTensor), in written
/// order. Throws InputError naming file and dataset on a missing time/cloud,
/// a bad shape or a length mismatch.
CloudData hdf5ReadCloud(const std::filesystem::path& h5file, const std::string& timeName, const std::string& cloud);

/// (Re)write the XDMF3 description `xmfFile` of everything in `h5file`
/// (atomically). Data paths are relative to the .xmf's folder when the .h5
/// lies in it, else absolute.
void writeXdmfForHdf5(const std::filesystem::path& h5file, const std::filesystem::path& xmfFile);

} // namespace sgf
