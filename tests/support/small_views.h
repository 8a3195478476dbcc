#pragma once
// View-build parameters for the small databases tests make: few views, small drawings, small
// vocabularies, so a build takes a second.
#include "database/view_features.h"

namespace s2d::testing {

inline database::ViewBuildParams small_view_params(int views, int image_size, int words, size_t samples, int iterations) {
    database::ViewBuildParams p;
    p.views = views;
    p.normalize.size = image_size;
    p.contours.image_size = image_size;
    p.vocabulary_words = words;
    p.vocabulary_samples = samples;
    p.kmeans_iterations = iterations;
    return p;
}

}  // namespace s2d::testing
