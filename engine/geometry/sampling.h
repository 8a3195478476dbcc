#pragma once
// Points spread over a mesh's surface, area-weighted and deterministic from a seed: the common
// input of OBBs, contacts, symmetry and shape distributions.
#include <cstdint>
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

// `count` points on the surface of the faces listed in `faces` (all faces when empty).
std::vector<glm::vec3> sample_surface(const Mesh& mesh, size_t count, uint64_t seed,
                                      const std::vector<uint32_t>& faces = {});

}  // namespace s2d::geometry
