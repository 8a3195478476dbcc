#include "engine/assembly/part_transform.h"

#include <limits>

namespace s2d::assembly {

geometry::Mesh transformed(const geometry::Mesh& mesh, const PartTransform& t) {
    geometry::Mesh out = mesh;
    for (glm::vec3& p : out.positions) p = t.apply(p);
    // A mirroring scale (an odd number of negative factors) would turn the faces inside out.
    if (t.scale.x * t.scale.y * t.scale.z < 0.0f)
        for (glm::uvec3& f : out.faces) std::swap(f.y, f.z);
    return out;
}

Box box_of(const geometry::Mesh& mesh) {
    if (mesh.positions.empty()) return {};
    Box b{glm::vec3(std::numeric_limits<float>::max()), glm::vec3(-std::numeric_limits<float>::max())};
    for (const glm::vec3& p : mesh.positions) {
        b.lo = glm::min(b.lo, p);
        b.hi = glm::max(b.hi, p);
    }
    return b;
}

}  // namespace s2d::assembly
