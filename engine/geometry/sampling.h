#pragma once
// Points spread over a mesh's surface, area-weighted and deterministic from a seed: the common
// input of OBBs, contacts, symmetry and shape distributions.
#include <cstdint>
#include <random>
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

// A uniform draw in [0, 1): bit for bit what std::uniform_real_distribution<double>(0, 1)
// gives on this engine with libstdc++ (one draw, as a double, over 2^64, kept below 1), so the
// samples are what they always were. libstdc++ works out log2 of the engine's range on every
// draw, a long double logarithm that an optimising compiler folds and the -O1 sanitizer and
// fuzz builds do not, where it dominated an import's time.
double unit_uniform(std::mt19937_64& rng);

// `count` points on the surface of the faces listed in `faces` (all faces when empty).
std::vector<glm::vec3> sample_surface(const Mesh& mesh, size_t count, uint64_t seed,
                                      const std::vector<uint32_t>& faces = {});

}  // namespace s2d::geometry
