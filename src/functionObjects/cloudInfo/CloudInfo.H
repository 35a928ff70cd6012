#pragma once
/*---------------------------------------------------------------------------*\
Description
    cloudInfo: particle count, kinetic energy sum(m v^2/2), elastic strain
    energy sum(V (p^2/2K + s:s/4G)), momentum sum(m v) and the largest speed.

Usage
    info { type cloudInfo; executeInterval 10; }
    -> postProcessing/info/<startTime>/cloudInfo.dat
       # Time nParticles kineticEnergy elasticEnergy momentum_x momentum_y momentum_z maxSpeed

    | keyword         | meaning                          | default |
    | type            | cloudInfo                        | -       |
    | executeInterval | run every N steps                | 1       |
    | enabled         | switch off without deleting      | yes     |
\*---------------------------------------------------------------------------*/
#include "cloud/SphCloud.H"
#include "functionObjects/FunctionObject.H"
#include "core/Pstream/Pstream.H"

#include <algorithm>

namespace sgf {

class CloudInfo : public FunctionObject {
public:
    CloudInfo(const std::string& name, const Dictionary& d, const FunctionObjectContext& ctx)
        : FunctionObject(name, d, ctx) {
        d.checkKeywords(commonKeywords());
        open("cloudInfo",
             {"cloudInfo of cloud " + ctx.cloud->name(),
              "Time nParticles kineticEnergy elasticEnergy momentum_x momentum_y momentum_z maxSpeed"});
    }
    void execute(double time) override {
        const auto& f = ctx_.cloud->fields();
        double ke = 0, vmax = 0;
        Vec3 mom;
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            ke += 0.5 * f.m[i] * mag2(f.v[i]);
            mom += f.m[i] * f.v[i];
            vmax = std::max(vmax, mag(f.v[i]));
        }
        std::vector<double> sums{double(f.nSoil), ke, ctx_.cloud->elasticEnergy(), mom.x, mom.y, mom.z};
        Pstream::sum(sums); // (every process's soil in a parallel run)
        vmax = Pstream::max(vmax);
        out_ << time << ' ' << static_cast<long>(sums[0]) << ' ' << sums[1] << ' ' << sums[2] << ' ' << sums[3] << ' '
             << sums[4] << ' ' << sums[5] << ' ' << vmax << '\n';
        out_.flush();
    }
};

} // namespace sgf
