#include "cloud/images/Images.H"

namespace sgf {

void Images::add(std::unique_ptr<BoundaryModel> model, const Dictionary& d, const ParticleFields& f, double reach) {
    model->checkSoil(f.x, f.nSoil, reach, d);
    if (model->wraps()) wrapping_.push_back(model.get());
    for (const auto& t : model->imageTransforms()) transforms_.push_back(t);
    models_.push_back(std::move(model));
}

void Images::wrap(ParticleFields& f) const {
    for (const BoundaryModel* p : wrapping_)
        for (std::size_t i = 0; i < f.nSoil; ++i) {
            const Vec3 s = p->wrap(f.x[i]);
            if (s.x != 0 || s.y != 0 || s.z != 0) f.x0[i] += s;
        }
}

void Images::rebuild(ParticleFields& f, double reach) const {
    f.resize(f.imagesBegin());
    for (std::size_t t = 0; t < transforms_.size(); ++t) {
        const ImageTransform& T = transforms_[t];
        const std::size_t nNow = f.size();
        for (std::size_t s = 0; s < nNow; ++s) {
            if (s >= f.nSoil && s < f.nSoil + f.nWall) continue; // walls are not copied
            if (!T.selects(f.x[s], reach)) continue;
            const std::size_t i = f.append(T.mapPoint(f.x[s]), f.m[s], f.rho[s], f.material[s], f.origId[s]);
            f.imageSource[i] = static_cast<int>(s);
            f.imagePlane[i] = static_cast<int>(t);
        }
    }
}

void Images::refresh(ParticleFields& f) const {
    for (std::size_t i = f.imagesBegin(); i < f.size(); ++i) { // in order: images of images follow their sources
        const int s = f.imageSource[i];
        const ImageTransform& T = transforms_[f.imagePlane[i]];
        f.x[i] = T.mapPoint(f.x[s]);
        f.v[i] = T.mapVector(f.v[s]);
        f.sigma[i] = T.mapTensor(f.sigma[s]);
        f.rho[i] = f.rho[s];
        f.strainRate[i] = T.mapTensor(f.strainRate[s]); // the source's last rates (smoothing uses them)
        f.spin[i] = T.mapSpin(f.spin[s]);
    }
}

} // namespace sgf
