#pragma once
/*---------------------------------------------------------------------------*\
Description
    wallMotion: the prescribed motion of walls (WallMotion.H) at every
    executed step: displacement since time 0, velocity and acceleration of
    each wall's translation. For a wall driven by a record or a sine sweep
    (RecordMotion.H) this is the processed input the soil received: the
    base motion that probes are measured against (particleProbes
    relativeTo) and that responseSpectrum reads (-probe FILE -column N).

Usage
    base
    {
        type            wallMotion;
        walls           (base);
        executeInterval 1;
    }
    -> postProcessing/base/<startTime>/wallMotion.dat
       # Time  base:d_x d_y d_z  base:U_x U_y U_z  base:a_x a_y a_z   (m, m/s, m/s^2)

    | keyword | meaning                 | default |
    | walls   | the walls to write      | -       |
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"

namespace sgf {

class WallMotionHistory : public FunctionObject {
public:
    WallMotionHistory(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
        : FunctionObject(name, d, ctx) {
        auto keys = commonKeywords();
        keys.push_back("walls");
        d.checkKeywords(keys);
        std::string columns = "Time";
        for (const auto& w : d.get<std::vector<std::string>>("walls")) {
            const int id = ctx.cloud->wallIndex(w);
            if (id < 0) d.error("walls", "no wall '" + w + "' in the cloud's boundaries");
            ids_.push_back(id);
            for (const char* q : {"d", "U", "a"})
                for (const char* c : {"_x", "_y", "_z"}) columns += " " + w + ":" + q + c;
        }
        if (ids_.empty()) d.error("walls", "expected at least one wall");
        open("wallMotion", {"prescribed wall motion (m, m/s, m/s^2) of cloud " + ctx.cloud->name(), columns});
        out_.precision(10);
    }
    void execute(double time) override {
        out_ << time;
        for (int id : ids_) {
            const WallMotion& m = ctx_.cloud->wallMotion(id);
            for (const Vec3& v : {m.displacementAt(time), m.velocityAt(time), m.accelerationAt(time)})
                out_ << ' ' << v.x << ' ' << v.y << ' ' << v.z;
        }
        out_ << '\n';
        out_.flush();
    }

private:
    std::vector<int> ids_;
};

} // namespace sgf
