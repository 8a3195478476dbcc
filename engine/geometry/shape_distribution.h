#pragma once
// The D2 shape distribution of Osada et al. 2002, "Shape distributions" (ACM TOG): the
// histogram of distances between random pairs of surface points, here with distances divided
// by their mean, so the descriptor ignores scale (parts of different sizes compare by shape).
#include <cstdint>
#include <vector>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

struct D2Params {
    int bins = 32;
    float max_ratio = 3.0f;  // distances up to this multiple of the mean distance are binned
    size_t pairs = 20000;
    uint64_t seed = 1;
};

// Normalised histogram (sums to 1) of pair distances / mean distance over [0, max_ratio].
std::vector<float> d2_distribution(const Mesh& mesh, const D2Params& params = {});

// L1 distance between two distributions of equal length.
float d2_distance(const std::vector<float>& a, const std::vector<float>& b);

}  // namespace s2d::geometry
