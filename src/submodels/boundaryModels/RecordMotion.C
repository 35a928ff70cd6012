#include "submodels/boundaryModels/RecordMotion.H"
#include "core/error/Error.H"
#include "core/primitives/FormatNumber.H"
#include "seismic/IntensityMeasures.H"
#include "seismic/RecordProcessing.H"

#include <algorithm>
#include <cmath>
#include <filesystem>

namespace sgf {

namespace {

/// The processing sub-dictionary as RecordProcessing (motionInfo's options, by the same names).
RecordProcessing readProcessing(const Dictionary& p) {
    p.checkKeywords({"baseline", "baselineFit", "taper", "highpass", "lowpass", "filterOrder", "causal"});
    RecordProcessing r;
    r.baselineOrder = p.getOrDefault<int>("baseline", -1);
    if (p.found("baselineFit"))
        r.baselineFit =
            baselineFitNamed(p.getWord("baselineFit", {"acceleration", "velocity", "displacement"}), p.scope());
    r.taperStart = r.taperEnd = p.getOrDefault<double>("taper", 0.0);
    r.highpassHz = p.getOrDefault<double>("highpass", 0.0);
    r.lowpassHz = p.getOrDefault<double>("lowpass", 0.0);
    r.filterOrder = p.getOrDefault<int>("filterOrder", 4);
    const std::string c = p.getWordOrDefault("causal", {"none", "highpass", "lowpass", "both"}, "none");
    r.causalHighpass = c == "highpass" || c == "both";
    r.causalLowpass = c == "lowpass" || c == "both";
    for (const char* k : {"highpass", "lowpass", "taper"})
        if (p.found(k) && !(p.get<double>(k) >= 0)) p.error(k, "expected a value >= 0");
    return r;
}

/// The sweep's samples [units of A]: a linear chirp from f0 to f1 over T with one-period ramps of f0.
AccelerationRecord sineSweep(const Dictionary& d) {
    const double A = d.get<double>("amplitude"), f0 = d.get<double>("startFrequency"),
                 f1 = d.get<double>("endFrequency"), T = d.get<double>("duration");
    if (!(f0 > 0)) d.error("startFrequency", "expected a frequency > 0 [Hz]");
    if (!(f1 > 0)) d.error("endFrequency", "expected a frequency > 0 [Hz]");
    if (!(T > 2.0 / f0))
        d.error("duration", "expected more than two periods of startFrequency (" + formatNumber(2 / f0) + " s)");
    AccelerationRecord r;
    r.name = "sineSweep";
    r.dt = 1.0 / (40.0 * std::max(f0, f1));
    const double ramp = 1.0 / f0;
    for (double tau = 0; tau <= T + 1e-12 * T; tau = static_cast<double>(r.a.size()) * r.dt) {
        const double phase = 2 * M_PI * (f0 * tau + (f1 - f0) * tau * tau / (2 * T));
        double w = 1;
        if (tau < ramp) w = 0.5 * (1 - std::cos(M_PI * tau / ramp));
        if (T - tau < ramp) w = 0.5 * (1 - std::cos(M_PI * (T - tau) / ramp));
        r.a.push_back(A * w * std::sin(phase));
    }
    // end at rest: subtract (alpha + beta tau) times the envelope so that the trapezoidal velocity
    // and displacement at the end are both zero (two linear conditions on alpha, beta)
    const std::size_t n = r.a.size();
    std::vector<double> e0(n), e1(n);
    for (std::size_t k = 0; k < n; ++k) {
        const double tau = static_cast<double>(k) * r.dt;
        double w = 1;
        if (tau < ramp) w = 0.5 * (1 - std::cos(M_PI * tau / ramp));
        if (T - tau < ramp) w = 0.5 * (1 - std::cos(M_PI * (T - tau) / ramp));
        e0[k] = w, e1[k] = w * tau / T;
    }
    const auto ends = [&](const std::vector<double>& x) { // (v, d) at the end
        const std::vector<double> v = integrateTrapezoidal(x, r.dt);
        return std::pair<double, double>{v.back(), integrateTrapezoidal(v, r.dt).back()};
    };
    const auto [va, da] = ends(r.a);
    const auto [v0, d0] = ends(e0);
    const auto [v1, d1] = ends(e1);
    const double det = v0 * d1 - v1 * d0;
    const double alpha = (va * d1 - v1 * da) / det, beta = (v0 * da - va * d0) / det;
    for (std::size_t k = 0; k < n; ++k) r.a[k] -= alpha * e0[k] + beta * e1[k];
    return r;
}

} // namespace

std::vector<std::string> RecordMotion::keywords() {
    return {"type",  "direction",  "scale",     "timeScale",      "startTime",    "file",    "deltaT",
            "units", "processing", "amplitude", "startFrequency", "endFrequency", "duration"};
}

RecordMotion::RecordMotion(const Dictionary& d) {
    d.checkKeywords(keywords());
    const std::string type = d.getWord("type", {"record", "sineSweep"});
    dir_ = d.get<Vec3>("direction");
    if (!(mag(dir_) > 0)) d.error("direction", "the direction is zero");
    dir_ = (1.0 / mag(dir_)) * dir_;
    const double scale = d.getOrDefault<double>("scale", 1.0), timeScale = d.getOrDefault<double>("timeScale", 1.0);
    if (!(timeScale > 0)) d.error("timeScale", "expected a factor > 0 (model time per record time)");
    t0_ = d.getOrDefault<double>("startTime", 0.0);
    const std::string units = d.getWordOrDefault("units", {"g", "SI"}, "g");
    AccelerationRecord rec;
    RecordProcessing processing;
    if (type == "record") {
        for (const char* k : {"amplitude", "startFrequency", "endFrequency", "duration"})
            if (d.found(k)) d.error(k, "belongs to a sineSweep, not to a record");
        std::filesystem::path file = d.get<std::string>("file");
        if (file.is_relative()) { // relative to the case: the folder above the dictionary's (constant/, system/)
            const auto& dict = d.keyPos("file").file;
            if (dict) file = std::filesystem::path(*dict).parent_path().parent_path() / file;
        }
        const double deltaT = d.getOrDefault<double>("deltaT", 0.0);
        if (d.found("deltaT") && !(deltaT > 0)) d.error("deltaT", "expected the record's step > 0 [s]");
        try {
            rec = AccelerationRecord::read(file, deltaT, units);
        } catch (const InputError& e) { d.error("file", e.what()); }
        if (d.found("processing")) processing = readProcessing(d.subDict("processing"));
    } else {
        for (const char* k : {"file", "deltaT"})
            if (d.found(k)) d.error(k, "belongs to a record, not to a sineSweep");
        rec = sineSweep(d);
        if (units == "SI")
            for (double& x : rec.a) x /= standardGravity;
        if (d.found("processing")) processing = readProcessing(d.subDict("processing"));
    }
    try {
        rec = processRecord(rec, processing);
    } catch (const InputError& e) { d.error("processing", e.what()); }
    step_ = timeScale * rec.dt;
    for (double g : rec.a) a_.push_back(scale * standardGravity * g);
    v_ = integrateTrapezoidal(a_, step_);
    d_ = integrateTrapezoidal(v_, step_);
    tEnd_ = t0_ + step_ * static_cast<double>(a_.size() - 1);
    double pga = 0, pgv = 0, pgd = 0;
    for (std::size_t k = 0; k < a_.size(); ++k) {
        pga = std::max(pga, std::abs(a_[k]));
        pgv = std::max(pgv, std::abs(v_[k]));
        pgd = std::max(pgd, std::abs(d_[k]));
    }
    pgv_ = pgv;
    description_ = type + " " + rec.name + " from " + formatNumber(t0_, 6) + " to " + formatNumber(tEnd_, 6) +
        " s, processing: " + processing.describe() + "; peaks " + formatNumber(pga / standardGravity, 4) + " g, " +
        formatNumber(pgv, 4) + " m/s, " + formatNumber(pgd, 4) + " m; left at the end " + formatNumber(v_.back(), 3) +
        " m/s (then at rest), " + formatNumber(d_.back(), 4) + " m";
}

double RecordMotion::scalarAt(const std::vector<double>& y, double t) const {
    const double s = (t - t0_) / step_;
    const std::size_t k = std::min(static_cast<std::size_t>(std::max(s, 0.0)), y.size() - 2);
    const double w = std::clamp(s - static_cast<double>(k), 0.0, 1.0);
    return (1 - w) * y[k] + w * y[k + 1];
}

Vec3 RecordMotion::accelerationAt(double t) const { return t < t0_ || t > tEnd_ ? Vec3{} : scalarAt(a_, t) * dir_; }

Vec3 RecordMotion::velocityAt(double t) const { return t < t0_ || t > tEnd_ ? Vec3{} : scalarAt(v_, t) * dir_; }

Vec3 RecordMotion::displacementAt(double t) const {
    if (t <= t0_) return {};
    if (t >= tEnd_) return d_.back() * dir_;
    // the exact integral of the piecewise-linear velocity: d_k + v_k tau + (v_k+1 - v_k) tau^2 / (2 step)
    const double s = (t - t0_) / step_;
    const std::size_t k = std::min(static_cast<std::size_t>(s), v_.size() - 2);
    const double tau = t - t0_ - static_cast<double>(k) * step_;
    return (d_[k] + v_[k] * tau + (v_[k + 1] - v_[k]) * tau * tau / (2 * step_)) * dir_;
}

std::string RecordMotion::describe() const { return description_; }

} // namespace sgf
