#include "engine/retrieval/sketch_encoder.h"

#include <stdexcept>

namespace s2d::retrieval {

SketchEncoder::SketchEncoder(const RetrievalIndex& index) : index_(&index) {
    if (!index.db().views)
        throw std::invalid_argument("the database has no views to match sketches against (build it with --views N)");
    const database::ViewData& views = *index.db().views;
    describer_ = std::make_unique<features::Describer>(views.params.describe, &views.vocabularies);
}

features::Words SketchEncoder::words_of_normalized(const features::LineImage& normalized) const {
    return describer_->words(index::Term::Sketch, normalized);
}

features::Words SketchEncoder::words_of_picture(const features::LineImage& picture) const {
    return words_of_normalized(describer_->normalize_picture(picture));
}

index::SparseHistogram SketchEncoder::encode_normalized(const features::LineImage& normalized) const {
    return index_->histogram(index::Term::Sketch, words_of_normalized(normalized));
}

index::SparseHistogram SketchEncoder::encode(const features::Sketch& sketch) const {
    return encode_normalized(describer_->normalize_sketch(sketch));
}

index::SparseHistogram SketchEncoder::encode_picture(const features::LineImage& picture) const {
    return encode_normalized(describer_->normalize_picture(picture));
}

}  // namespace s2d::retrieval
