/*---------------------------------------------------------------------------*\
Description
    XDMF3 description of an HDF5 cloud file (see Hdf5CloudIO.H): one
    Temporal collection of Polyvertex grids per cloud, written atomically.
\*---------------------------------------------------------------------------*/
#include "core/error/Error.H"
#include "io/AtomicFiles.H"
#include "io/FoamFile.H"
#include "io/Hdf5CloudIO.H"
#include "io/Hdf5Detail.H"

#include <map>

namespace fs = std::filesystem;

namespace sgf {

namespace {

std::string xmlEscape(const std::string& s) {
    std::string o;
    for (char c : s) {
        switch (c) {
        case '&': o += "&amp;"; break;
        case '<': o += "&lt;"; break;
        case '>': o += "&gt;"; break;
        case '"': o += "&quot;"; break;
        default: o += c;
        }
    }
    return o;
}

struct GridEntry {
    double time;
    std::string group;
    h5::CloudInfo info;
};

void dataItem(std::string& x, const std::string& ref, const std::string& path, hsize_t rows, int cols, bool integer) {
    x += "          <DataItem Dimensions=\"" + std::to_string(rows);
    if (cols > 1) x += " " + std::to_string(cols);
    x += integer ? "\" NumberType=\"Int\"" : "\" NumberType=\"Float\"";
    x += " Precision=\"8\" Format=\"HDF\">" + xmlEscape(ref + ":" + path) + "</DataItem>\n";
}

fs::path canonicalDir(const fs::path& p) {
    std::error_code ec;
    const fs::path d = p.has_parent_path() ? p.parent_path() : fs::path(".");
    fs::path c = fs::weakly_canonical(fs::absolute(d, ec), ec);
    return ec ? fs::absolute(d) : c;
}

} // namespace

void writeXdmfForHdf5(const fs::path& h5file, const fs::path& xmfFile) {
    std::vector<std::string> order; // clouds, first-seen order
    std::map<std::string, std::vector<GridEntry>> grids;
    hsize_t nIds = 0; // length of /vertexIds
    {
        h5::QuietErrors quiet;
        const h5::Handle fapl = h5::fileAccess();
        h5::Handle f(H5Fopen(h5file.c_str(), H5F_ACC_RDONLY, fapl), H5Fclose);
        if (!f.valid()) throw RunError(h5file.string() + ": cannot open as an HDF5 file");
        try {
            if (h5::isDataset(f, "vertexIds")) nIds = h5::datasetInfo(f, "vertexIds").rows;
            for (const h5::TimeGroup& t : h5::timeGroups(f)) {
                h5::Handle g(H5Gopen2(f, t.group.c_str(), H5P_DEFAULT), H5Gclose);
                for (const std::string& c : h5::linkNames(g)) {
                    if (!h5::isGroup(g, c)) continue;
                    if (!grids.count(c)) order.push_back(c);
                    grids[c].push_back({t.time, t.group, h5::cloudInfo(g, c)});
                }
            }
        } catch (const std::exception& e) { throw RunError(h5file.string() + ": " + e.what()); }
    }

    const std::string ref = canonicalDir(h5file) == canonicalDir(xmfFile)
        ? h5file.filename().string()
        : fs::absolute(h5file).lexically_normal().string();

    std::string x = "<?xml version=\"1.0\" ?>\n<!DOCTYPE Xdmf SYSTEM \"Xdmf.dtd\" []>\n"
                    "<Xdmf Version=\"3.0\">\n  <Domain>\n";
    for (const std::string& cloud : order) {
        x += "    <Grid Name=\"" + xmlEscape(cloud) + "\" GridType=\"Collection\" CollectionType=\"Temporal\">\n";
        for (const GridEntry& e : grids[cloud]) {
            const hsize_t n = e.info.size;
            const std::string base = "/" + e.group + "/" + cloud + "/";
            std::string tv;
            appendScalar(tv, e.time, 17);
            x += "      <Grid Name=\"" + xmlEscape(cloud) + "\" GridType=\"Uniform\">\n";
            x += "        <Time Value=\"" + tv + "\"/>\n";
            const std::string ns = std::to_string(n);
            x += "        <Topology TopologyType=\"Polyvertex\" NumberOfElements=\"" + ns + "\" NodesPerElement=\"1\"";
            if (n == 0 || nIds < n) {
                x += "/>\n"; // points without vertex cells
            } else { // one vertex cell per point: ids 0..n-1 from /vertexIds
                x += ">\n          <DataItem ItemType=\"HyperSlab\" Dimensions=\"" + ns +
                    "\" Type=\"HyperSlab\">\n            <DataItem Dimensions=\"3 1\" "
                    "Format=\"XML\">0 1 " +
                    ns + "</DataItem>\n  ";
                dataItem(x, ref, "/vertexIds", nIds, 1, true);
                x += "          </DataItem>\n        </Topology>\n";
            }
            x += "        <Geometry GeometryType=\"XYZ\">\n";
            dataItem(x, ref, base + "positions", n, 3, false);
            x += "        </Geometry>\n";
            for (const h5::DatasetInfo& d : e.info.fields) {
                const char* type = nullptr;
                int cols = 1;
                switch (d.kind) {
                case h5::Kind::label:
                case h5::Kind::scalar: type = "Scalar"; break;
                case h5::Kind::vector:
                    type = "Vector";
                    cols = 3;
                    break;
                case h5::Kind::symmTensor:
                    type = "Tensor6";
                    cols = 6;
                    break;
                case h5::Kind::other: break;
                }
                if (!type || d.rows != n) continue;
                x += "        <Attribute Name=\"" + xmlEscape(d.name) + "\" AttributeType=\"" + type +
                    "\" Center=\"Node\">\n";
                dataItem(x, ref, base + d.name, n, cols, d.kind == h5::Kind::label);
                x += "        </Attribute>\n";
            }
            x += "      </Grid>\n";
        }
        x += "    </Grid>\n";
    }
    x += "  </Domain>\n</Xdmf>\n";
    writeFileAtomic(xmfFile, x);
}

} // namespace sgf
