#include "engine/assembly/fit.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace s2d::assembly {

std::optional<Rect> sketch_rect(const features::Sketch& sketch, const CanvasView& canvas) {
    Rect r{glm::vec2(std::numeric_limits<float>::max()), glm::vec2(-std::numeric_limits<float>::max())};
    bool any = false;
    // Strokes are recorded in the sketch's own canvas size; map them onto this canvas first.
    float to_canvas = float(canvas.size) / float(std::max(1, std::max(sketch.canvas_width, sketch.canvas_height)));
    for (const features::Stroke& s : sketch.strokes)
        for (glm::vec2 p : s.points) {
            glm::vec2 q = canvas.to_plane(p * to_canvas);
            r.lo = glm::min(r.lo, q);
            r.hi = glm::max(r.hi, q);
            any = true;
        }
    if (!any) return std::nullopt;
    return r;
}

Rect projected_rect(const geometry::Mesh& mesh, const CanvasView& canvas) {
    Rect r{glm::vec2(std::numeric_limits<float>::max()), glm::vec2(-std::numeric_limits<float>::max())};
    for (const glm::vec3& p : mesh.positions) {
        glm::vec2 q = canvas.project(p);
        r.lo = glm::min(r.lo, q);
        r.hi = glm::max(r.hi, q);
    }
    if (mesh.positions.empty()) return {};
    return r;
}

PartTransform fit_to_sketch(const geometry::Mesh& part, const CanvasView& canvas, const Rect& sketch) {
    Rect own = projected_rect(part, canvas);
    glm::vec2 ps = own.size(), ss = sketch.size();
    const float thin = 0.15f;  // a side under this share of the other is "nearly a line"
    float scale = 1.0f;
    auto ratio = [](float a, float b) { return b > 1e-6f ? a / b : 1.0f; };
    bool sketch_thin_x = ss.x < thin * ss.y, sketch_thin_y = ss.y < thin * ss.x;
    if (sketch_thin_x || ps.x < thin * ps.y)
        scale = ratio(ss.y, ps.y);
    else if (sketch_thin_y || ps.y < thin * ps.x)
        scale = ratio(ss.x, ps.x);
    else
        scale = std::sqrt(ratio(ss.x, ps.x) * ratio(ss.y, ps.y));
    if (!std::isfinite(scale) || scale <= 0.0f) scale = 1.0f;
    // Keep the part within a sane range of its own size: a stray dot must not shrink it to nothing.
    scale = std::clamp(scale, 0.1f, 10.0f);
    // The point under the centre of the part's own projected rectangle, at its box centre's
    // depth, goes under the sketch's centre: for a part whose silhouette is not centred on its
    // box (a back that leans, a bent arm) the box centre would land beside the sketch.
    glm::vec3 centre = box_of(part).centre();
    const float depth = glm::dot(centre, canvas.frame.toward_camera);
    glm::vec3 anchor = canvas.unproject(own.centre(), depth);
    glm::vec3 target = canvas.unproject(sketch.centre(), depth * scale);
    return {glm::vec3(scale), target - scale * anchor};
}

}  // namespace s2d::assembly
