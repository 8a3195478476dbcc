#include "engine/session/canvas_hits.h"

#include <algorithm>

#include "engine/assembly/fit.h"
#include "engine/session/session.h"

namespace s2d::session {

std::string guess_label(const database::Database& db, const SessionState& state, const std::vector<glm::vec2>& stroke) {
    const assembly::CanvasView canvas = canvas_of(state);
    glm::vec2 lo(1e9f), hi(-1e9f);
    for (glm::vec2 p : stroke) {
        const glm::vec2 q = canvas.to_plane(p);
        lo = glm::min(lo, q), hi = glm::max(hi, q);
    }
    std::string best = database::class_labels(state.object_class).front();
    float best_overlap = -1.0f;
    for (const database::Part& p : db.models[state.reference_model].parts) {
        const assembly::Rect r = assembly::projected_rect(p.mesh, canvas);
        const glm::vec2 a = glm::max(lo, r.lo), b = glm::min(hi, r.hi);
        float overlap = std::max(0.0f, b.x - a.x) * std::max(0.0f, b.y - a.y);
        // Negative and small: any overlap beats every miss, and among misses the nearest wins.
        if (overlap <= 0.0f) overlap = -glm::distance(0.5f * (lo + hi), r.centre()) * 1e-3f;
        if (overlap > best_overlap) best_overlap = overlap, best = p.label;
    }
    return best;
}

std::optional<size_t> nearest_stroke(const features::Sketch& sketch, glm::vec2 p, float within) {
    auto distance_to_segment = [p](glm::vec2 a, glm::vec2 b) {
        const glm::vec2 d = b - a;
        const float len2 = glm::dot(d, d);
        const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, d) / len2, 0.0f, 1.0f) : 0.0f;
        return glm::distance(p, a + t * d);
    };
    std::optional<size_t> best;
    float best_d = within;
    for (size_t i = 0; i < sketch.strokes.size(); ++i) {
        const std::vector<glm::vec2>& pts = sketch.strokes[i].points;
        for (size_t k = 0; k < pts.size(); ++k)
            if (const float d = distance_to_segment(pts[k], pts[k + 1 < pts.size() ? k + 1 : k]); d < best_d)
                best_d = d, best = i;
    }
    return best;
}

}  // namespace s2d::session
