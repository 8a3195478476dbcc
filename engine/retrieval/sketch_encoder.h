#pragma once
// A sketch as the sketch term of Eq. 1 sees it: described by the database's own describe
// pipeline (features::Describer with the parameters and vocabularies the database stores), so
// it is normalised, thinned, described and quantised exactly as the build did its drawings,
// then weighted by TF-IDF.
#include <memory>

#include "engine/features/describe.h"
#include "engine/features/strokes.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::retrieval {

class SketchEncoder {
public:
    // Throws when the index's database has no views.
    explicit SketchEncoder(const RetrievalIndex& index);

    // The words of a drawing already normalised by describer().
    features::Words words_of_normalized(const features::LineImage& normalized) const;
    // Any line picture (a scan, a contour render), normalised first.
    features::Words words_of_picture(const features::LineImage& picture) const;

    index::SparseHistogram encode_normalized(const features::LineImage& normalized) const;
    index::SparseHistogram encode(const features::Sketch& sketch) const;
    index::SparseHistogram encode_picture(const features::LineImage& picture) const;

    const features::Describer& describer() const { return *describer_; }
    const features::NormalizeParams& normalize() const { return describer_->params().normalize; }

private:
    const RetrievalIndex* index_;
    std::unique_ptr<features::Describer> describer_;
};

}  // namespace s2d::retrieval
