#include "ui/studio/bench_scene.h"

#include <cmath>
#include <random>

#include <nlohmann/json.hpp>

namespace s2d::studio {

void add_bench_scene(session::Session& session, int strokes) {
    using nlohmann::json;
    constexpr size_t kParts = 6;
    const database::Database& db = session.db();
    const session::SessionState& s = session.state();
    const uint32_t reference = s.reference_model;
    const database::Model& ref = db.models[reference];
    auto choose = [&](const database::Model& m, size_t part) {
        session.apply({{"op", "choose"}, {"rank", 0}, {"part", {{"model", m.name}, {"part", part}}}});
    };
    // The reference's own parts (one of each mirrored pair), then the class's other models'.
    for (size_t i = 0; i < ref.parts.size() && session.state().design.parts.size() < kParts; ++i)
        if (ref.parts[i].counterpart < 0 || size_t(ref.parts[i].counterpart) > i) choose(ref, i);
    for (uint32_t m = 0; m < db.models.size() && session.state().design.parts.size() < kParts; ++m) {
        const database::Model& other = db.models[m];
        if (m == reference || other.object_class != session.state().object_class) continue;
        for (size_t i = 0; i < other.parts.size() && session.state().design.parts.size() < kParts; ++i)
            if (other.parts[i].counterpart < 0) choose(other, i);
    }
    session.apply({{"op", "label"}, {"label", ref.parts[0].label}});
    std::mt19937 rng(1);
    std::uniform_real_distribution<float> u(20.0f, float(session::kCanvasSize) - 20.0f);
    for (int i = 0; i < strokes; ++i) {
        const glm::vec2 a(u(rng), u(rng));
        json points = json::array();
        for (int k = 0; k < 12; ++k) points.push_back({a.x + 3.0f * float(k), a.y + 8.0f * std::sin(float(k) * 0.6f)});
        session.apply({{"op", "stroke"}, {"points", points}});
    }
}

}  // namespace s2d::studio
