#pragma once
// A 2-D lattice of soil particles for the unit tests: nx x ny particles at the cell centres of a
// grid of spacing dx whose lower corner is `origin`, density rho (mass rho dx^2), one material,
// the velocity u(x) of each particle's position.
#include "cloud/SphCloud.H"

#include <string>
#include <vector>

namespace sgf::test {

struct Lattice {
    CloudGeometry geom;
    CloudData soil;
};

template <class Velocity> Lattice lattice2D(int nx, int ny, double dx, double rho, Velocity u, const Vec3& origin = {},
                                            const std::string& material = "solid") {
    Lattice b;
    b.geom.dim = 2;
    b.geom.spacing = dx;
    b.geom.materialNames = {material};
    b.soil.name = "soil";
    std::vector<double> m, r;
    std::vector<long> mat, id;
    std::vector<Vec3> U;
    for (int j = 0; j < ny; ++j)
        for (int i = 0; i < nx; ++i) {
            const Vec3 x = origin + Vec3{(i + 0.5) * dx, (j + 0.5) * dx, 0};
            b.soil.positions.push_back(x);
            m.push_back(rho * dx * dx);
            r.push_back(rho);
            mat.push_back(0);
            id.push_back(static_cast<long>(id.size()));
            U.push_back(u(x));
        }
    b.soil.scalarFields = {{"mass", m}, {"rho", r}};
    b.soil.labelFields = {{"material", mat}, {"origId", id}};
    b.soil.vectorFields = {{"U", U}};
    return b;
}

/// constant/cloudProperties of a linear-elastic solid for a lattice (material "solid": rho 1000,
/// E 1e6, nu 0.3), cubic spline h = 1.2 dx, leap-frog, no viscosity, no gravity unless `extra`
/// gives one, with `extra` appended.
inline std::string elasticProps(const std::string& extra = "") {
    return std::string("kernel { type cubicSpline; } smoothingLengthRatio 1.2; integrator { type leapFrog; }\n"
                       "artificialViscosity { type none; }\n"
                       "materials { solid { type linearElastic; rho 1000; E 1e6; nu 0.3; } }\n") +
        extra + (extra.find("gravity") == std::string::npos ? "\ngravity (0 0 0);\n" : "");
}

/// The cloud of a lattice with elasticProps(extra); `source` names the text in error messages.
inline SphCloud elasticCloud(const Lattice& lat, const std::string& extra, const std::string& source = "<string>") {
    return SphCloud("soil", Dictionary::fromString(elasticProps(extra), source), lat.geom, lat.soil, nullptr);
}

} // namespace sgf::test
