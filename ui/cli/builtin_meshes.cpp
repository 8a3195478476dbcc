#include "ui/cli/builtin_meshes.h"

#include <cmath>
#include <stdexcept>

#include "engine/geometry/primitives.h"

namespace s2d::cli {

namespace {
// A turned vase: a wavy profile, so the drawing has suggestive contours as well as outlines.
geometry::Mesh make_vase() {
    std::vector<glm::vec2> profile;
    const int rows = 96;
    for (int i = 0; i <= rows; ++i) {
        float t = float(i) / float(rows);
        float r = 0.35f + 0.25f * std::sin(3.0f * t + 0.4f) + 0.06f * std::sin(14.0f * t);
        profile.push_back({r, -1.0f + 2.0f * t});
    }
    return geometry::make_revolution(profile, 96);
}
}  // namespace

std::vector<std::string> builtin_names() { return {"builtin:sphere", "builtin:torus", "builtin:vase"}; }

std::optional<geometry::Mesh> builtin_mesh(const std::string& spec) {
    const std::string prefix = "builtin:";
    if (spec.rfind(prefix, 0) != 0) return std::nullopt;
    std::string name = spec.substr(prefix.size());
    if (name == "sphere") return geometry::make_icosphere(1.0f, 4);
    if (name == "torus") return geometry::make_torus(1.0f, 0.4f, 96, 48);
    if (name == "vase") return make_vase();
    throw std::invalid_argument("unknown builtin mesh '" + spec + "' (builtin:sphere, builtin:torus, builtin:vase)");
}

}  // namespace s2d::cli
