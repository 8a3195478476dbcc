#pragma once
// A sketch as the sketch term of Eq. 1 sees it: normalised, thinned, described by GALF and
// quantised into the database's sketch vocabulary, exactly as the build drew its parts
// (same image size, same Gabor bank), then weighted by TF-IDF.
#include <memory>

#include "engine/features/galf.h"
#include "engine/features/strokes.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::retrieval {

class SketchEncoder {
public:
    // Throws when the index's database has no views.
    explicit SketchEncoder(const RetrievalIndex& index);

    // `normalized`: a line drawing already normalised to the database's drawing size.
    index::SparseHistogram encode_normalized(const features::LineImage& normalized) const;
    index::SparseHistogram encode(const features::Sketch& sketch) const;
    index::SparseHistogram encode_picture(const features::LineImage& picture) const;
    const features::NormalizeParams& normalize() const { return normalize_; }

private:
    const RetrievalIndex* index_;
    features::NormalizeParams normalize_;
    std::unique_ptr<features::GalfExtractor> galf_;
};

}  // namespace s2d::retrieval
