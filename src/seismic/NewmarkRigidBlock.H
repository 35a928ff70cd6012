#pragma once
/*---------------------------------------------------------------------------*\
Description
    Newmark's rigid sliding block (Newmark 1965; docs/theory.md Eq. 12.1-12.3), as
    SLAMMER 1.1 computes it (Jibson et al. 2013, "rigorous" rigid-block
    analysis): a block on a plane slides downslope, one direction only, when
    the base acceleration a(t) passes the yield acceleration ky g, and stops
    when its velocity relative to the base returns to zero:
        relative acceleration  y = a - ky g   while sliding (or starting: a > ky g), else 0
        relative velocity      v_k = v_k-1 + dt/2 (y_k + y_k-1), floored at 0 (then y_k = 0)
        displacement           u_k = u_k-1 + dt/2 (v_k + v_k-1)      (trapezoidal rule)
    The onset sample: sliding starts at the first sample whose acceleration
    exceeds ky g (y of that sample enters with the previous sample's y, which
    is 0). As in SLAMMER, a sample of exactly zero acceleration is skipped
    (the state is left as it is) in the "normal" direction; the "inverse"
    direction is the record times -1, where zero samples are not skipped.

Usage
    NewmarkResult r = newmarkRigidBlock(record.a, record.dt, 0.1, 0.4 / 0.616);  // ky 0.1 g, scaled
\*---------------------------------------------------------------------------*/
#include <vector>

namespace sgf {

struct NewmarkResult {
    double displacement = 0; ///< permanent displacement [cm]
    std::vector<double> history; ///< displacement at each sample [cm]
};

/// Rigid-block sliding of a record accG [g] at step dt [s], scaled by `scale` (negative: the
/// inverse direction), yield acceleration ky [g].
NewmarkResult newmarkRigidBlock(const std::vector<double>& accG, double dt, double ky, double scale);

} // namespace sgf
