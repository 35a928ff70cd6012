#pragma once
/*---------------------------------------------------------------------------*\
Description
    The state of a case on disk and back: a time folder holds the clouds
    (lagrangian/soil, lagrangian/walls), the cloud geometry facts
    (uniform/lagrangian/<cloud>/cloudProperties: geometry positions;
    dimension; particleSpacing; materials (...); walls (...)), and the restart
    data (uniform/time: value, name, index, deltaT, integratorMemory).
    Time folders are written atomically; the one-cell constant/polyMesh that
    ParaView and foamToVTK need is kept enclosing every particle ever written.
\*---------------------------------------------------------------------------*/
#include "core/primitives/Vec3.H"
#include "core/time/Time.H"
#include "io/CloudData.H"
#include "io/CloudGeometry.H"
#include "io/FoamCloudIO.H"

#include <filesystem>
#include <memory>
#include <string>

namespace sgf {

class Hdf5CloudWriter;
class SphCloud;

struct RestartInfo {
    double value = 0;
    long index = 0;
    double deltaT = 0;
    double integratorMemory = 0;
    bool found = false;
};

CloudGeometry readCloudGeometry(const std::filesystem::path& timeDir, const std::string& cloud);
std::string cloudGeometryText(const CloudGeometry& g);
RestartInfo readRestartInfo(const std::filesystem::path& timeDir);

/// Clouds of a time folder (foam files, or the run's HDF5 file when the folder has none).
struct CaseClouds {
    CloudGeometry geometry;
    CloudData soil;
    CloudData walls;
    bool hasWalls = false;
};
CaseClouds readCaseClouds(const std::filesystem::path& caseDir, const std::string& timeName,
                          const std::string& cloud = "soil");

class StateWriter {
public:
    StateWriter(const Time& runTime, const SphCloud& cloud);
    ~StateWriter();
    /// Write the current state as time folder `name` (Time::writeName); returns the folder.
    std::filesystem::path write(const Time& runTime, const std::string& name);

private:
    const SphCloud& cloud_;
    Vec3 lo_, hi_;
    bool haveBox_ = false;
    std::unique_ptr<Hdf5CloudWriter> h5_;
};

} // namespace sgf
