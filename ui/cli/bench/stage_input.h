#pragma once
// The input every stage benchmark runs on, `s2d bench` and bench/features_bench alike: the
// parts of the default collection's first chair, drawn from the view sphere on the CPU, each
// drawing normalised, thinned and described. Real contour drawings, the same on every machine
// (the collection is generated from a seed), so runs compare.
#include <string>
#include <vector>

#include "engine/contours/contour_mesh.h"
#include "engine/contours/view_sphere.h"
#include "engine/features/line_image.h"
#include "engine/geometry/mesh.h"

namespace s2d::cli::bench {

struct StageInput {
    std::vector<geometry::Mesh> parts;
    std::vector<std::string> labels;  // of the parts
    std::vector<contours::ContourMesh> meshes;
    std::vector<contours::ViewFrame> views;
    std::vector<features::LineImage> normalized;  // every view of every part
    std::vector<features::LineImage> thinned;
    std::vector<float> features;         // every drawing's descriptors, in order
    std::vector<size_t> feature_counts;  // how many each drawing has
    int feature_dims = 0;
    std::string description;  // "N parts of a generated chair (T triangles), V views each, 320 x 320"
};

// At most `max_parts` parts (0: all), each from `views` view-sphere directions.
StageInput make_stage_input(size_t max_parts, int views);

}  // namespace s2d::cli::bench
