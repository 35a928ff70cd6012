#pragma once
/*---------------------------------------------------------------------------*\
Description
    Time histories of cloud fields at probes, from the written time folders
    (OpenFOAM lagrangian files, or the run's HDF5 file <case>/<case>.h5 where a
    time has no foam files), in the layout of OpenFOAM's `probes` function
    object:

        postProcessing/probeHistories/<t0>/<field>      t0 = first selected time
            # Probe 0 (0.1 0.2 0)  # crest: particle origId 17 at (0.1 0.2 0)
            # Probe 1 (0.3 0 0)  # toe: point
            #       Probe             0             1
            #        Time
                        0   (0 0 0)   (0 0 0)
                      0.1   (1 0 0)   (0.5 0 0)

    Probes (dictionary order):
        particle  the particle nearest `location` at the first selected time
                  (or the one with `origId N`), then followed by its origId;
                  a followed particle that vanished gives nan (warned once).
                  A location farther than maxDistance from every particle is
                  an error: it would follow a particle that is not there.
        point     a fixed point; Shepard-normalised kernel interpolation
                  sum_j f_j V_j W(|x - x_j|, h) / sum_j V_j W, V_j = mass/rho
                  (1 without those fields), h = smoothingLengthRatio *
                  particleSpacing; nan when no particle lies inside the support
                  (a point the soil reaches later). A point that no particle comes
                  within maxDistance of at any selected time is an error (it would
                  read nan throughout); one that no particle comes inside the
                  support of, a warning. Label fields take the nearest particle
                  inside the support.
    maxDistance (metres): by default 3 particle spacings, for a point probe at
    least its kernel's support (2 h). On the lattice every point inside the
    soil or on its surface lies within sqrt(dim)/2 spacings of a particle, and
    beyond the support (2.4 spacings at the default h) no particle is seen, so
    3 spacings leave room for a surface that has moved and catch a location in
    the wrong units or far off. No check where the spacing is unknown (no
    cloudProperties and no particleSpacing) unless maxDistance is given.
    Errors name the file, line, probe, the distance and the nearest particle.
    In 2-D clouds (cloudProperties `dimension 2`) distances ignore z.

    Fields: any written field (label, scalar, vector, symmTensor, positions);
    components <vector>_x|_y|_z|_mag and <symmTensor>_xx|_xy|_xz|_yy|_yz|_zz;
    derived (unless written under that name): p = -tr(sigma)/3,
    q = sqrt(3 J2) = sqrt(1.5 dev(sigma):dev(sigma)), acceleration =
    dU/dt of each particle (followed by origId) from the neighbouring written
    times: the 3-point (second-order, non-uniform) central difference,
    one-sided at the first and last written time. Neighbouring written times
    are used even where the selection (-time) leaves them out, so a row does
    not depend on the selection. Derived and component values are formed per
    particle and then interpolated.

Usage (system/probeHistoriesDict)
    fields  (U displacement acceleration sigma sigma_xy p q epsilonP);
    cloud   soil;
    probes
    {
        crest { type particle; location (0.1 0.2 0); }
        toe   { type point;    location (0.3 0 0); smoothingLengthRatio 1.5; maxDistance 0.1; }
        tag   { type particle; origId 42; }
    }
    // or, OpenFOAM-style:  probeLocations ((0.1 0.2 0) (0.3 0 0)); mode point;

    | keyword              | meaning                                  | default             |
    | fields               | fields to probe                          | -                   |
    | cloud                | cloud name                               | soil                |
    | probes               | named probe sub-dictionaries             | -                   |
    | probeLocations       | list of points (instead of probes)       | -                   |
    | mode                 | particle or point, for probeLocations    | point               |
    | smoothingLengthRatio | h / particleSpacing for point probes     | 1.2                 |
    | maxDistance          | farthest from a particle [m]; per probe too | 3 dx (point: >= 2 h)|
    | kernel               | { type cubicSpline; } or wendlandC2      | cubicSpline         |
    | particleSpacing      | overrides cloudProperties' spacing       | from cloudProperties|
    | writePrecision       | significant digits written               | controlDict's, or 6 |
    | relativeTo           | a wall of constant/cloudProperties: U, displacement, acceleration (and their _x _y _z) less its prescribed motion (WallMotion.H) | none |
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "core/primitives/Vec3.H"

#include <array>
#include <filesystem>
#include <iosfwd>
#include <string>
#include <vector>

namespace sgf {

struct ProbeSpec {
    enum class Type { particle, point };
    std::string name;
    Type type = Type::point;
    Vec3 location;
    bool byId = false; ///< particle probe given by `origId`
    long origId = -1;
    double smoothingLengthRatio = 1.2;
    double maxDistance = 0; ///< [m] farthest from the nearest particle; 0: the default
    std::string key; ///< keyword of the probe in `probes` (for messages)
};

struct ProbeHistoriesSettings {
    std::string cloud = "soil";
    std::vector<std::string> fields;
    std::vector<ProbeSpec> probes;
    std::string kernel = "cubicSpline";
    double particleSpacing = 0; ///< 0: from uniform/lagrangian/<cloud>/cloudProperties
    int writePrecision = 0; ///< 0: controlDict's writePrecision, or 6
    std::string relativeTo; ///< a wall: U, displacement, acceleration less its prescribed motion
};

/// Read and check a probeHistoriesDict (InputErrors name file:line:keyword).
ProbeHistoriesSettings readProbeHistoriesSettings(const Dictionary& d);

/// Up to 6 components (1 scalar, 3 vector, 6 symmTensor xx xy xz yy yz zz).
using ProbeValue = std::array<double, 6>;

struct ProbeFieldHistory {
    std::string field;
    int nComponents = 1; ///< 1, 3 or 6
    bool integer = false; ///< label field (written without decimals)
    std::vector<std::vector<ProbeValue>> values; ///< [time][probe]
};

struct ProbeHistoriesResult {
    std::vector<std::string> timeNames; ///< selected times
    std::vector<double> times;
    std::vector<ProbeSpec> probes;
    std::vector<Vec3> headerLocations; ///< location written in `# Probe i (x y z)`
    std::vector<std::string> probeNotes; ///< text after the location (`# crest: particle ...`)
    std::vector<long> followedIds; ///< particle probes: origId followed (-1 for points)
    std::vector<ProbeFieldHistory> fields;
    std::vector<std::string> warnings;
    std::filesystem::path outputDir; ///< set when written
    std::vector<std::filesystem::path> files;
};

/// With s.relativeTo: U, displacement and acceleration (and their _x, _y, _z) of r less the wall's
/// prescribed motion, read from caseDir/constant/cloudProperties (ProbeHistoriesRelative.C).
/// Errors name `dict` (the probeHistoriesDict), its line and the keyword.
void subtractWallMotion(const std::filesystem::path& caseDir, const Dictionary& dict, const ProbeHistoriesSettings& s,
                        ProbeHistoriesResult& r);

struct ProbeHistoriesOptions {
    std::string timeRange; ///< -time RANGE ("" = all)
    bool latestTime = false; ///< -latestTime (the last of the selected times)
    bool write = true; ///< write postProcessing/probeHistories/<t0>/<field>
    std::ostream* log = nullptr; ///< progress and warnings (nullptr: quiet)
};

/// The whole utility: select times, read clouds, evaluate, write. `dict` is the
/// probeHistoriesDict (its positions are used in error messages).
ProbeHistoriesResult runProbeHistories(const std::filesystem::path& caseDir, const Dictionary& dict,
                                       const ProbeHistoriesOptions& opt);

/// Same, reading <case>/system/probeHistoriesDict.
ProbeHistoriesResult runProbeHistories(const std::filesystem::path& caseDir, const ProbeHistoriesOptions& opt);

/// Write one file per field below `dir` (created); returns the files.
std::vector<std::filesystem::path> writeProbeHistories(const std::filesystem::path& dir, const ProbeHistoriesResult& r,
                                                       int precision);

/// Text of one field's file (what writeProbeHistories writes).
std::string probeHistoryText(const ProbeHistoriesResult& r, const ProbeFieldHistory& f, int precision);

/// Written times of `cloud` in the case: time folders holding lagrangian/<cloud>
/// positions, and the times of the case's HDF5 file (reading one whose group lacks
/// the cloud is an error naming it); sorted, each time name once.
std::vector<std::pair<double, std::string>> probeHistoriesTimes(const std::filesystem::path& caseDir,
                                                                const std::string& cloud);

/// The run's HDF5 file <case>/<case folder name>.h5 (or the only *.h5 in the
/// case folder); empty path when there is none.
std::filesystem::path probeHistoriesHdf5File(const std::filesystem::path& caseDir);

} // namespace sgf
