#pragma once
// Where a placed part goes: an axis-aligned scale and a translation in the class frame.
// Every model of a class shares that frame (+y up, +z front, database/model.h), so a part
// keeps its orientation when it moves from its source model into a design; only its size
// (the sketch fit, the stitching scale) and position (rules R1-R3) change.
#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::assembly {

struct PartTransform {
    glm::vec3 scale{1.0f};
    glm::vec3 translation{0.0f};

    glm::vec3 apply(glm::vec3 p) const { return scale * p + translation; }
    // This transform followed by `then`.
    PartTransform then(const PartTransform& next) const {
        return {next.scale * scale, next.scale * translation + next.translation};
    }
    bool operator==(const PartTransform&) const = default;
};

// Scaling by `s` about the fixed point `centre`.
inline PartTransform scaling_about(glm::vec3 centre, glm::vec3 s) { return {s, centre - s * centre}; }
inline PartTransform translation_by(glm::vec3 t) { return {glm::vec3(1.0f), t}; }

geometry::Mesh transformed(const geometry::Mesh& mesh, const PartTransform& t);

// Axis-aligned box of a mesh in the class frame: what the placement rules measure.
struct Box {
    glm::vec3 lo{0.0f}, hi{0.0f};
    glm::vec3 centre() const { return 0.5f * (lo + hi); }
    glm::vec3 size() const { return hi - lo; }
};
Box box_of(const geometry::Mesh& mesh);
inline Box transformed(const Box& b, const PartTransform& t) {
    glm::vec3 a = t.apply(b.lo), c = t.apply(b.hi);
    return {glm::min(a, c), glm::max(a, c)};
}

}  // namespace s2d::assembly
