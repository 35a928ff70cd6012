#pragma once
/*---------------------------------------------------------------------------*\
Description
    wallLoads: the force and torque the soil puts on walls (docs/theory.md Eq. 9.1, 9.2; the
    study's Eq. 3-62...3-64, SphCloud::wallLoad), with the walls' displacement
    since the start, and what a test reads from them:
      - `pressure`: the force along `direction` over `area` (a footing: the
        vertical force over its width, per unit length in 2-D);
      - `vane { diameter d; height h; }`: the undrained strength from the
        torque about `axis`, Su = T / (pi d^2 (h/2 + d/6)) (Eq. 3-62).
    In a case with symmetry planes the loads are those of the modelled part;
    `multiplier` scales them to the whole (2 for a half footing's force).

Usage
    footing
    {
        type       wallLoads;
        walls      (footing);          // summed
        origin     (0 0 0);            // for the torque
        direction  (0 -1 0);           // pressure = multiplier F.direction / area
        area       3.04;               // [m^2] (2-D: width x 1 m)
        multiplier 2;                  // half model
        executeInterval 20;
    }
    -> postProcessing/footing/<startTime>/wallLoads.dat
       # Time Fx Fy Fz Tx Ty Tz Ux Uy Uz [pressure] [Su]

    | keyword    | meaning                                          | default |
    | walls      | wall names (setParticles walls)                  | -       |
    | origin     | torque reference point                           | (0 0 0) |
    | multiplier | factor on force and torque (symmetry)            | 1       |
    | direction  | unit direction for the pressure column           | -       |
    | area       | loaded area for the pressure column [m^2]        | -       |
    | axis       | torque axis for Su                               | (0 0 1) |
    | vane       | { diameter; height; } blade size for Su [m]      | -       |
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"
#include "functionObjects/wallLoads/VaneStrength.H"

#include <sstream>

namespace sgf {

class WallLoads : public FunctionObject {
public:
    WallLoads(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
        : FunctionObject(name, d, ctx) {
        auto keys = commonKeywords();
        keys.insert(keys.end(), {"walls", "origin", "multiplier", "direction", "area", "axis", "vane"});
        d.checkKeywords(keys);
        const SphCloud& c = *ctx.cloud;
        for (const auto& w : d.get<std::vector<std::string>>("walls")) {
            const int id = c.wallIndex(w);
            if (id < 0) {
                std::string list;
                for (const auto& n : c.geometry().wallNames) list += " " + n;
                d.error("walls", "no wall '" + w + "' in the cloud (walls:" + list + ")");
            }
            ids_.push_back(id);
            start_.push_back(c.wallLoad(id, {}).centroid);
        }
        if (ids_.empty()) d.error("walls", "expected at least one wall name");
        origin_ = d.getOrDefault<Vec3>("origin", Vec3{});
        multiplier_ = d.getOrDefault<double>("multiplier", 1.0);
        std::string cols = "Time Fx Fy Fz Tx Ty Tz Ux Uy Uz";
        if (d.found("direction") != d.found("area"))
            d.error(d.found("area") ? "area" : "direction", "the pressure needs both direction and area");
        if (d.found("area")) {
            area_ = d.get<double>("area");
            if (!(area_ > 0)) d.error("area", "expected a positive area [m^2]");
            direction_ = d.get<Vec3>("direction");
            if (!(mag(direction_) > 0)) d.error("direction", "the direction is zero");
            direction_ = (1.0 / mag(direction_)) * direction_;
            cols += " pressure";
        }
        axis_ = d.getOrDefault<Vec3>("axis", Vec3{0, 0, 1});
        if (!(mag(axis_) > 0)) d.error("axis", "the axis is zero");
        axis_ = (1.0 / mag(axis_)) * axis_;
        if (d.found("vane")) {
            const Dictionary& v = d.subDict("vane");
            v.checkKeywords({"diameter", "height"});
            vaneD_ = v.get<double>("diameter");
            vaneH_ = v.get<double>("height");
            if (!(vaneD_ > 0 && vaneH_ > 0)) v.error("diameter", "expected a positive diameter and height [m]");
            cols += " Su";
        }
        open("wallLoads",
             {"wallLoads on" +
                  [&] {
                      std::string s;
                      for (int id : ids_) s += " " + c.geometry().wallNames[id];
                      return s;
                  }() +
                  " (force and torque from the soil, x multiplier " + num(multiplier_) + ")",
              cols});
    }

    void execute(double time) override {
        Vec3 F, T, U;
        for (std::size_t k = 0; k < ids_.size(); ++k) {
            const auto l = ctx_.cloud->wallLoad(ids_[k], origin_);
            F += l.force;
            T += l.torque;
            if (k == 0) U = l.centroid - start_[0];
        }
        F = multiplier_ * F;
        T = multiplier_ * T;
        out_ << time << ' ' << F.x << ' ' << F.y << ' ' << F.z << ' ' << T.x << ' ' << T.y << ' ' << T.z << ' ' << U.x
             << ' ' << U.y << ' ' << U.z;
        if (area_ > 0) out_ << ' ' << dot(F, direction_) / area_;
        if (vaneD_ > 0) out_ << ' ' << vaneStrength(std::abs(dot(T, axis_)), vaneD_, vaneH_);
        out_ << '\n';
        out_.flush();
    }

private:
    static std::string num(double v) {
        std::ostringstream s;
        s << v;
        return s.str();
    }
    std::vector<int> ids_;
    std::vector<Vec3> start_;
    Vec3 origin_, direction_, axis_;
    double multiplier_ = 1, area_ = 0, vaneD_ = 0, vaneH_ = 0;
};

} // namespace sgf
