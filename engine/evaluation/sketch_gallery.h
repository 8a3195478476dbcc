#pragma once
// A picture of the simulated user's sketches: for one model of each class, its largest part's
// drawing on the canvas and the human sketch model's strokes at each noise level, a row per
// class (docs/evaluation.md shows it; `s2d eval` writes it as sketches.png).
#include <vector>

#include "engine/database/store.h"
#include "engine/evaluation/human_sketch.h"
#include "engine/image/png.h"

namespace s2d::evaluation {

image::Image8 sketch_gallery(const database::Database& db, const HumanSketchParams& params,
                             const std::vector<float>& levels, float azimuth, float elevation, uint64_t seed);

}  // namespace s2d::evaluation
