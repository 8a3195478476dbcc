#include "ui/cli/bench/stage_input.h"

#include <algorithm>

#include "database/generator.h"
#include "engine/contours/contour_cpu.h"
#include "engine/features/galf.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"

namespace s2d::cli::bench {

StageInput make_stage_input(size_t max_parts, int views) {
    StageInput in;
    const database::GeneratedModel chair = database::generate_model(database::ObjectClass::Chair, 0, {});
    const size_t pieces = max_parts ? std::min(max_parts, chair.pieces.size()) : chair.pieces.size();
    for (size_t p = 0; p < pieces; ++p) {
        in.parts.push_back(chair.pieces[p].mesh);
        in.labels.push_back(database::label_of_node(chair.pieces[p].name));
        in.meshes.push_back(contours::prepare_contour_mesh(chair.pieces[p].mesh));
    }
    in.views = contours::ViewSphere(views).frames();
    size_t triangles = 0;
    for (const contours::ContourMesh& m : in.meshes) triangles += m.indices.size() / 3;
    const features::NormalizeParams normalize;
    in.description = std::to_string(pieces) + " parts of a generated chair (" + std::to_string(triangles) +
                     " triangles), " + std::to_string(in.views.size()) + " views each, " +
                     std::to_string(normalize.size) + " x " + std::to_string(normalize.size);
    for (const contours::ContourMesh& m : in.meshes) {
        const contours::LineImages li = contours::render_contours_cpu(m, in.views, {});
        for (int v = 0; v < li.views; ++v)
            in.normalized.push_back(
                features::normalize_image(features::LineImage(li.size, li.size, li.view(v)), normalize));
    }
    for (const features::LineImage& im : in.normalized) in.thinned.push_back(features::skeletonize(im));
    const features::GalfExtractor galf(normalize.size);
    in.feature_dims = galf.params().dims();
    for (const features::LineImage& s : in.thinned) {
        const features::GalfFeatures f = galf.extract(s);
        in.features.insert(in.features.end(), f.values.begin(), f.values.end());
        in.feature_counts.push_back(f.count());
    }
    return in;
}

}  // namespace s2d::cli::bench
