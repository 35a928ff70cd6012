#pragma once
/*---------------------------------------------------------------------------*\
Description
    Piecewise-linear cohesion through measured points (for calibration against
    data): c is interpolated between the points and constant beyond the last
    one (and before the first).

Usage
    softening { type table; epsilonP (0 0.05 0.2); c (69e3 30e3 15e3); }

    | keyword  | meaning                                     | units | default |
    | epsilonP | accumulated equivalent plastic strains, increasing | - | -   |
    | c        | cohesion at each of them (>= 0)             | Pa    | -       |
\*---------------------------------------------------------------------------*/
#include "submodels/softeningLaws/SofteningLaw.H"

#include <algorithm>
#include <vector>

namespace sgf {

class TableSoftening : public SofteningLaw {
public:
    explicit TableSoftening(const Dictionary& d)
        : e_(d.get<std::vector<double>>("epsilonP")), c_(d.get<std::vector<double>>("c")) {
        d.checkKeywords({"type", "epsilonP", "c"});
        if (e_.empty()) d.error("epsilonP", "expected at least one point");
        if (c_.size() != e_.size())
            d.error("c",
                    "expected " + std::to_string(e_.size()) + " values, one per epsilonP point, got " +
                        std::to_string(c_.size()));
        for (std::size_t k = 0; k < e_.size(); ++k) {
            if (k > 0 && !(e_[k] > e_[k - 1])) d.error("epsilonP", "the strains must increase strictly");
            if (c_[k] < 0) d.error("c", "the cohesion must be >= 0");
        }
    }
    double c(double e) const override {
        const std::size_t k = segment(e);
        if (k == npos) return e <= e_.front() ? c_.front() : c_.back();
        const double t = (e - e_[k]) / (e_[k + 1] - e_[k]);
        return c_[k] + t * (c_[k + 1] - c_[k]);
    }
    double Hp(double e) const override {
        const std::size_t k = segment(e);
        return k == npos ? 0.0 : (c_[k + 1] - c_[k]) / (e_[k + 1] - e_[k]);
    }

private:
    static constexpr std::size_t npos = static_cast<std::size_t>(-1);
    /// Segment [e_k, e_k+1) holding e, or npos outside the table.
    std::size_t segment(double e) const {
        if (e < e_.front() || e >= e_.back()) return npos;
        return static_cast<std::size_t>(std::upper_bound(e_.begin(), e_.end(), e) - e_.begin()) - 1;
    }
    std::vector<double> e_, c_;
};

} // namespace sgf
