#pragma once
/*---------------------------------------------------------------------------*\
Description
    The boundaries without particles of a cloud (symmetry planes, periodic
    pairs: BoundaryModel::imageTransforms) and the image particles they make:
    the soil within reach of a plane copied, mirrored or shifted, stored after
    the walls and the halo (ParticleFields: [imagesBegin(), size())), rebuilt with the
    neighbour lists and refreshed from their sources every evaluation. Images
    of images (corners) follow from applying the transforms in order. A
    boundary that wraps (periodic) puts a soil particle that left its box
    back by whole periods at a rebuild.
\*---------------------------------------------------------------------------*/
#include "core/dictionary/Dictionary.H"
#include "particles/ParticleFields.H"
#include "submodels/boundaryModels/BoundaryModel.H"

#include <memory>
#include <string>
#include <vector>

namespace sgf {

class Images {
public:
    /// A boundary model that makes images (of entry d of `boundaries`). reach: how far from a
    /// plane the soil is copied (kernel support plus skin).
    void add(std::unique_ptr<BoundaryModel> model, const Dictionary& d, const ParticleFields& f, double reach);
    bool empty() const { return transforms_.empty(); }
    std::size_t nWrapping() const { return wrapping_.size(); }
    std::size_t nBoundaries() const { return models_.size(); }

    /// Put soil particles that left a periodic box back (their start positions move along, so
    /// the displacement x - x0 stays continuous).
    void wrap(ParticleFields& f) const;
    /// Drop the old images and copy the soil (and earlier images) within reach of each plane.
    void rebuild(ParticleFields& f, double reach) const;
    /// The images' state from their sources (positions, velocities, stress, density, rates).
    void refresh(ParticleFields& f) const;
    /// The transform of image i (f.imagePlane).
    const ImageTransform& transformOf(const ParticleFields& f, std::size_t i) const {
        return transforms_[f.imagePlane[i]];
    }
    /// value[i] = map(T, value[source]) for every image i of f, in order (images of images follow).
    template <class T, class Map> void copyToImages(const ParticleFields& f, std::vector<T>& value, Map&& map) const {
        for (std::size_t i = f.imagesBegin(); i < f.size(); ++i)
            value[i] = map(transforms_[f.imagePlane[i]], value[f.imageSource[i]]);
    }

private:
    std::vector<std::unique_ptr<BoundaryModel>> models_;
    std::vector<ImageTransform> transforms_; ///< theirs, in order (f.imagePlane indexes it)
    std::vector<const BoundaryModel*> wrapping_;
};

} // namespace sgf
