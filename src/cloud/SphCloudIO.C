#include "cloud/SphCloud.H"
#include "core/Pstream/Pstream.H"

namespace sgf {

void SphCloud::readSoil(const CloudData& soil) {
    const std::size_t n = soil.size();
    f_.nSoil = n;
    f_.resize(n);
    f_.x = soil.positions;
    f_.m = requireField(soil.findScalar("mass"), n, "mass");
    f_.rho = requireField(soil.findScalar("rho"), n, "rho");
    const auto& mat = requireField(soil.findLabel("material"), n, "material");
    const auto& ids = requireField(soil.findLabel("origId"), n, "origId");
    for (std::size_t i = 0; i < n; ++i) {
        f_.material[i] = static_cast<int>(mat[i]);
        f_.origId[i] = ids[i];
        if (f_.material[i] < 0 || f_.material[i] >= static_cast<int>(geom_.materialNames.size()))
            throw InputError("particle " + std::to_string(i) + " has material index " + std::to_string(mat[i]) +
                             " outside the material list");
    }
    if (auto* U = soil.findVector("U")) f_.v = requireField(U, n, "U");
    if (auto* s = soil.findSymmTensor("sigma")) f_.sigma = requireField(s, n, "sigma");
    if (auto* d = soil.findVector("displacement")) {
        requireField(d, n, "displacement");
        for (std::size_t i = 0; i < n; ++i) f_.x0[i] = f_.x[i] - (*d)[i];
    } else {
        f_.x0 = f_.x;
    }
    // rates of the last evaluation, written with the state: the leap-frog predictor of the
    // first step after a restart needs them to reproduce the uninterrupted run
    {
        auto* a = soil.findVector("dvdt");
        auto* dr = soil.findScalar("drhodt");
        auto* e = soil.findSymmTensor("strainRate");
        auto* w = soil.findVector("spin");
        if (a && dr && e && w) {
            std::copy(requireField(a, n, "dvdt").begin(), a->end(), f_.dvdt.begin());
            std::copy(requireField(dr, n, "drhodt").begin(), dr->end(), f_.drhodt.begin());
            std::copy(requireField(e, n, "strainRate").begin(), e->end(), f_.strainRate.begin());
            std::copy(requireField(w, n, "spin").begin(), w->end(), f_.spin.begin());
            ratesValid_ = true;
            ratesFromRestart_ = true;
        }
    }
}

void SphCloud::restoreModelState(const CloudData& soil) {
    const std::size_t n = f_.nSoil;
    for (auto& kv : f_.scalarState)
        if (auto* s = soil.findScalar(kv.first)) kv.second = requireField(s, n, kv.first);
    for (auto& kv : f_.tensorState)
        if (auto* s = soil.findSymmTensor(kv.first)) kv.second = requireField(s, n, kv.first);
}

int SphCloud::wallIndex(const std::string& wallName) const { return walls_.index(wallName); }

SphCloud::WallLoad SphCloud::wallLoad(int wallId, const Vec3& origin) const {
    const bool corrected = kernelCorrection_ == 2 && Binv_.size() == f_.size(); // the pair force of the loop
    WallLoad l = walls_.load(wallId, origin, f_, nl_, kernel_->table(), ranges(), corrected ? &Binv_ : nullptr,
                             0.5 * geom_.spacing);
    if (parallel()) { // the force and torque of every process's soil (the wall particles: every process's own)
        std::vector<double> ft{l.force.x, l.force.y, l.force.z, l.torque.x, l.torque.y, l.torque.z};
        Pstream::sum(ft);
        l.force = {ft[0], ft[1], ft[2]};
        l.torque = {ft[3], ft[4], ft[5]};
    }
    return l;
}

double SphCloud::elasticEnergy() const {
    double e = 0;
    for (std::size_t i = 0; i < f_.nSoil; ++i) {
        const auto& el = materials_[f_.material[i]].model->elastic();
        const SymmTensor& s = f_.sigma[i];
        const double p = s.tr() / 3.0;
        const SymmTensor d = dev(s);
        const double w = p * p / (2.0 * el.K) + ddot(d, d) / (4.0 * el.G);
        e += w * f_.m[i] / f_.rho[i];
    }
    return e;
}

CloudData SphCloud::soilData() const {
    CloudData c;
    c.name = name_;
    const std::size_t n = f_.nSoil;
    c.positions.assign(f_.x.begin(), f_.x.begin() + n);
    std::vector<long> mat(n), ids(n);
    std::vector<Vec3> disp(n);
    for (std::size_t i = 0; i < n; ++i) {
        mat[i] = f_.material[i];
        ids[i] = f_.origId[i];
        disp[i] = f_.x[i] - f_.x0[i];
    }
    c.labelFields = {{"material", mat}, {"origId", ids}};
    c.scalarFields = {{"rho", std::vector<double>(f_.rho.begin(), f_.rho.begin() + n)},
                      {"mass", std::vector<double>(f_.m.begin(), f_.m.begin() + n)}};
    for (const auto& kv : f_.scalarState) c.scalarFields.push_back(kv);
    c.scalarFields.push_back({"drhodt", std::vector<double>(f_.drhodt.begin(), f_.drhodt.begin() + n)});
    c.vectorFields = {{"U", std::vector<Vec3>(f_.v.begin(), f_.v.begin() + n)},
                      {"displacement", disp},
                      {"dvdt", std::vector<Vec3>(f_.dvdt.begin(), f_.dvdt.begin() + n)},
                      {"spin", std::vector<Vec3>(f_.spin.begin(), f_.spin.begin() + n)}};
    c.symmTensorFields = {{"sigma", std::vector<SymmTensor>(f_.sigma.begin(), f_.sigma.begin() + n)},
                          {"strainRate", std::vector<SymmTensor>(f_.strainRate.begin(), f_.strainRate.begin() + n)}};
    for (const auto& kv : f_.tensorState) c.symmTensorFields.push_back(kv);
    return c;
}

CloudData SphCloud::wallsData() const {
    CloudData c;
    c.name = "walls";
    const std::size_t b = f_.nSoil, n = f_.nWall;
    c.positions.assign(f_.x.begin() + b, f_.x.begin() + b + n);
    std::vector<long> wid(n), ids(n);
    for (std::size_t k = 0; k < n; ++k) {
        wid[k] = f_.material[b + k];
        ids[k] = f_.origId[b + k];
    }
    c.labelFields = {{"wallId", wid}, {"origId", ids}};
    c.scalarFields = {{"wallDistance", walls_.distances()},
                      {"mass", std::vector<double>(f_.m.begin() + b, f_.m.begin() + b + n)}};
    c.vectorFields = {{"U", std::vector<Vec3>(f_.v.begin() + b, f_.v.begin() + b + n)},
                      {"wallNormal", walls_.normals()}};
    if (partition_) { // a parallel run: every process holds every wall particle, writes those of its cuts
        std::vector<std::size_t> mine;
        for (std::size_t k = 0; k < n; ++k)
            if (partition_->owner(c.positions[k]) == Pstream::rank()) mine.push_back(k);
        c = subset(c, mine);
    }
    return c;
}

} // namespace sgf
