#pragma once
/*---------------------------------------------------------------------------*\
Description
    runout: the front of the soil along `axis` measured from `origin`
    (the furthest particle, as the study measures the run-out distance, plus
    half a particle spacing for the particle's own extent) and the deposit
    height above `origin` along -gravity (highest particle + dx/2).

Usage
    front { type runout; axis (1 0 0); origin (0 0 0); executeInterval 20; }
    -> postProcessing/front/<startTime>/runout.dat
       # Time front height

    | keyword | meaning                               | default   |
    | axis    | direction of the run-out              | (1 0 0)   |
    | origin  | where distances and heights start     | (0 0 0)   |
    | up      | height direction                      | -gravity  |
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"
#include "core/Pstream/Pstream.H"

#include <algorithm>

namespace sgf {

class Runout : public FunctionObject {
public:
    Runout(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
        : FunctionObject(name, d, ctx) {
        auto kw = commonKeywords();
        kw.insert(kw.end(), {"axis", "origin", "up"});
        d.checkKeywords(kw);
        axis_ = unit(d, "axis", d.getOrDefault<Vec3>("axis", Vec3{1, 0, 0}));
        origin_ = d.getOrDefault<Vec3>("origin", Vec3{});
        const Vec3 g = ctx.cloud->gravity();
        const Vec3 up0 = mag(g) > 0 ? -g : Vec3{0, 1, 0};
        up_ = unit(d, "up", d.getOrDefault<Vec3>("up", up0));
        open("runout",
             {"runout of cloud " + ctx.cloud->name() + " along (" + str(axis_) + ") from (" + str(origin_) + ")",
              "Time front height"});
    }
    void execute(double time) override {
        const auto& f = ctx_.cloud->fields();
        double front = -1e300, height = -1e300;
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            front = std::max(front, dot(f.x[i] - origin_, axis_));
            height = std::max(height, dot(f.x[i] - origin_, up_));
        }
        front = Pstream::max(front); // (every process's soil in a parallel run)
        height = Pstream::max(height);
        const double half = 0.5 * ctx_.cloud->geometry().spacing;
        out_ << time << ' ' << front + half << ' ' << height + half << '\n';
        out_.flush();
    }

private:
    static Vec3 unit(const Dictionary& d, const std::string& k, Vec3 v) {
        const double l = mag(v);
        if (!(l > 0)) d.error(k, "expected a non-zero vector");
        return (1.0 / l) * v;
    }
    static std::string str(const Vec3& v) {
        return std::to_string(v.x) + " " + std::to_string(v.y) + " " + std::to_string(v.z);
    }
    Vec3 axis_, origin_, up_;
};

} // namespace sgf
