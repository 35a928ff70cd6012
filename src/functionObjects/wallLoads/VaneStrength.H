#pragma once
// Vane shear strength from the torque on the blade (the study's Eq. 3-62): a cylinder of
// diameter d and height h sheared at Su on its side and both ends carries
// T = Su pi d^2 (h/2 + d/6).
#include <cmath>

namespace sgf {

inline double vaneStrength(double torque, double diameter, double height) {
    return torque / (M_PI * diameter * diameter * (0.5 * height + diameter / 6.0));
}

} // namespace sgf
