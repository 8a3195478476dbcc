#pragma once
// A model of a person sketching a part over its drawing, for the evaluation harness: from the
// part's contour image at a view, a "sketch" that keeps the large shape and loses detail the
// way quick drawings do. Seeded, documented in docs/evaluation.md:
//   - small scale and offset errors (the sketch is normalised again, as any sketch is);
//   - wobble: every line pixel displaced by a smooth random field of a few pixels;
//   - gaps: line pixels erased in short runs along the drawing;
//   - dropped interior lines: pixels away from the outline erased with a probability;
//   - line width change: the result drawn with a random pen of 1 to 3 pixels.
#include <cstdint>

#include "engine/features/line_image.h"

namespace s2d::evaluation {

struct SketchModel {
    float wobble_px = 2.0f;        // amplitude of the smooth displacement
    float gap_probability = 0.08f; // chance that a gap starts at a line pixel
    int gap_length_px = 6;
    float drop_interior = 0.35f;   // share of interior (non-outline) line pixels dropped
    float scale_error = 0.08f;     // uniform in [1 - e, 1 + e]
    float offset_error = 0.05f;    // of the image size
};

// `drawing`: a normalised line image (engine/features/normalize.h).
features::LineImage simulate_sketch(const features::LineImage& drawing, const SketchModel& model, uint64_t seed);

}  // namespace s2d::evaluation
