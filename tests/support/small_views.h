#pragma once
// View-build parameters for the small databases tests make: few views, small drawings, small
// vocabularies, so a build takes a second.
#include "database/view_build.h"

namespace s2d::testing {

inline database::ViewBuildParams small_view_params(int views, int image_size, int words, size_t samples,
                                                   int iterations) {
    database::ViewBuildParams p;
    p.views = views;
    p.describe.normalize.size = image_size;
    p.describe.contours.image_size = image_size;
    p.vocabulary_words = words;
    p.vocabulary_samples = samples;
    p.kmeans_iterations = iterations;
    return p;
}

}  // namespace s2d::testing

#include "database/default_database.h"

namespace s2d::testing {

// A generated database of `count` models with small views (by default 6 directions, 128 px,
// 40 words): what the retrieval and session tests run on.
inline database::Database small_generated_database(
    int count, const database::ViewBuildParams& views = small_view_params(6, 128, 40, 20000, 5)) {
    database::GeneratorParams g;
    g.count = count;
    database::Database out = database::build_default_database(g);
    out.views = database::build_view_data(out.models, views);
    return out;
}

}  // namespace s2d::testing
