#pragma once
// Scale normalisation of line images (paper: "we scale the images being matched into
// 320 x 320 pixels"): the lines' bounding box is scaled, aspect preserved, to fill the image
// less a margin, and centred. Also the centre window that s_detail compares (paper: "a small
// window at the center of the bounding box ... 2/3 area of the (normalized) bounding box").
#include <glm/glm.hpp>

#include "engine/features/line_image.h"
#include "engine/features/strokes.h"

namespace s2d::features {

struct NormalizeParams {
    int size = 320;                   // output is size x size
    float margin = 0.05f;             // empty border on each side, as a fraction of size
    float window_area = 2.0f / 3.0f;  // centre window area as a fraction of the bounding box's
    float stroke_width_px = 2.0f;     // line width when strokes are drawn at the output size

    bool operator==(const NormalizeParams&) const = default;
};

// A region of a source image in continuous pixel coordinates.
struct Region {
    glm::vec2 min{0.0f}, max{0.0f};
    glm::vec2 size() const { return max - min; }
};

// Resamples `region` of `image` into a size x size image, aspect preserved, centred, so the
// region's longer side spans size * (1 - 2 margin). A destination pixel is a line when any
// source pixel under it, inside the region, is (max-pooling), so thin lines survive
// shrinking and nothing outside the region shows.
LineImage resample_region(const LineImage& image, const Region& region, const NormalizeParams& params);

// The lines' bounding box scaled into size x size. An image without lines stays empty.
LineImage normalize_image(const LineImage& image, const NormalizeParams& params = {});

// Strokes mapped straight onto the normalised size x size image (crisper than rasterising at
// canvas size and resampling). Throws SketchError for an empty sketch.
LineImage normalize_sketch(const Sketch& sketch, const NormalizeParams& params = {});

// The centre window of a normalised image's lines: same centre as their bounding box, each
// side scaled by sqrt(window_area).
Region centre_window(const LineImage& normalized, const NormalizeParams& params = {});

// The centre window resampled to size x size: the image s_detail compares.
LineImage centre_window_image(const LineImage& normalized, const NormalizeParams& params = {});

}  // namespace s2d::features
