#include "engine/retrieval/sketch_encoder.h"

#include <stdexcept>

#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/index/vocabulary.h"

namespace s2d::retrieval {

SketchEncoder::SketchEncoder(const RetrievalIndex& index) : index_(&index) {
    if (!index.db().views) throw std::invalid_argument("the database has no views to match sketches against (build it with --views N)");
    const database::ViewBuildParams& p = index.db().views->params;
    normalize_ = p.normalize;
    galf_ = std::make_unique<features::GalfExtractor>(normalize_.size, p.galf);
}

index::SparseHistogram SketchEncoder::encode_normalized(const features::LineImage& normalized) const {
    features::LineImage skeleton = features::skeletonize(normalized);
    std::vector<uint32_t> words = index::assign_words(index_->db().views->vocabularies[0], galf_->extract(skeleton).values);
    return index_->histogram(index::Term::Sketch, std::vector<uint16_t>(words.begin(), words.end()));
}

index::SparseHistogram SketchEncoder::encode(const features::Sketch& sketch) const {
    return encode_normalized(features::normalize_sketch(sketch, normalize_));
}

index::SparseHistogram SketchEncoder::encode_picture(const features::LineImage& picture) const {
    return encode_normalized(features::normalize_image(picture, normalize_));
}

}  // namespace s2d::retrieval
