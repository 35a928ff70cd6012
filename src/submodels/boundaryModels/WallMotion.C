#include "submodels/boundaryModels/WallMotion.H"

namespace sgf {

WallMotion::WallMotion(const Dictionary& d) {
    if (d.found("rotation")) {
        const Dictionary& r = d.subDict("rotation");
        r.checkKeywords({"origin", "axis", "omega", "rampTime"});
        rampTime_ = r.getOrDefault<double>("rampTime", 0.0);
        if (rampTime_ < 0) r.error("rampTime", "expected a ramp time >= 0 [s]");
        origin_ = r.getOrDefault<Vec3>("origin", Vec3{});
        axis_ = r.get<Vec3>("axis");
        if (!(mag(axis_) > 0)) r.error("axis", "the rotation axis is zero");
        axis_ = (1.0 / mag(axis_)) * axis_;
        omega_ = r.get<double>("omega");
    }
    if (d.found("motion")) {
        if (d.found("velocity")) d.error("motion", "give the wall a velocity or a motion, not both");
        if (d.found("rotation")) d.error("motion", "a wall driven by a motion does not rotate as well");
        record_ = std::make_shared<const RecordMotion>(d.subDict("motion"));
        return;
    }
    const TokenList* vt = d.found("velocity") ? &d.stream("velocity") : nullptr;
    if (vt && !vt->empty() && (*vt)[0].isWord() && (*vt)[0].text == "table") {
        readTable(d, *vt);
        velocity_ = velocityAt(times_.front());
    } else {
        velocity_ = d.getOrDefault<Vec3>("velocity", Vec3{});
    }
}

void WallMotion::readTable(const Dictionary& d, const TokenList& t) {
    // table ( (t (vx vy vz)) ... )
    std::size_t i = 1;
    auto bad = [&](const std::string& m) {
        d.error("velocity",
                m + (i < t.size() ? " at '" + t[i].text + "' (item " + std::to_string(i) + ")" : " at the end") +
                    "; expected 'velocity table ((t0 (vx vy vz)) (t1 (vx vy vz)) ...);' with rising times");
    };
    auto expect = [&](char c) {
        if (i >= t.size() || !t[i].isPunct(c)) bad(std::string("expected '") + c + "'");
        ++i;
    };
    auto number = [&]() {
        if (i >= t.size() || !t[i].isNumber()) bad("expected a number");
        return t[i++].number;
    };
    expect('(');
    while (i < t.size() && !t[i].isPunct(')')) {
        expect('(');
        const double time = number();
        expect('(');
        Vec3 v;
        v.x = number();
        v.y = number();
        v.z = number();
        expect(')');
        expect(')');
        if (!times_.empty() && !(time > times_.back())) bad("the times must rise");
        times_.push_back(time);
        values_.push_back(v);
    }
    expect(')');
    if (i != t.size()) bad("nothing may follow the table");
    if (times_.empty()) bad("the table is empty");
}

Vec3 WallMotion::velocityAt(double t) const {
    if (record_) return record_->velocityAt(t);
    if (times_.empty()) return velocity_;
    if (t <= times_.front()) return values_.front();
    if (t >= times_.back()) return values_.back();
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    const double a = (t - times_[k - 1]) / (times_[k] - times_[k - 1]);
    return (1 - a) * values_[k - 1] + a * values_[k];
}

Vec3 WallMotion::displacementAt(double t) const {
    if (record_) return record_->displacementAt(t);
    if (times_.empty()) return t * velocity_;
    // the table held at its ends, integrated exactly (trapezoids up to the knot before t)
    const auto v = [&](double s) { return velocityAt(s); };
    const double t0 = std::min(0.0, t), t1 = std::max(0.0, t), sign = t >= 0 ? 1.0 : -1.0;
    Vec3 sum;
    double a = t0;
    for (std::size_t k = 0; k <= times_.size(); ++k) {
        const double b = k < times_.size() ? std::min(std::max(times_[k], t0), t1) : t1;
        if (b > a) sum += (0.5 * (b - a)) * (v(a) + v(b));
        a = std::max(a, b);
    }
    return sign * sum;
}

Vec3 WallMotion::accelerationAt(double t) const {
    if (record_) return record_->accelerationAt(t);
    if (times_.size() < 2 || t <= times_.front() || t >= times_.back()) return {};
    const std::size_t k = static_cast<std::size_t>(std::upper_bound(times_.begin(), times_.end(), t) - times_.begin());
    return (1.0 / (times_[k] - times_[k - 1])) * (values_[k] - values_[k - 1]);
}

} // namespace sgf
