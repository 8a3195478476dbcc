#include "engine/evaluation/part_similarity.h"

#include <algorithm>

#include "engine/geometry/shape_distribution.h"

namespace s2d::evaluation {

glm::vec3 box_proportions(const database::Part& p) {
    glm::vec3 e = p.obb.half_extent;
    float v[3] = {e.x, e.y, e.z};
    std::sort(v, v + 3, [](float a, float b) { return a > b; });
    return v[0] > 0.0f ? glm::vec3(1.0f, v[1] / v[0], v[2] / v[0]) : glm::vec3(0.0f);
}

float part_shape_distance(const database::Part& a, const database::Part& b) {
    float d2 = a.d2.size() == b.d2.size() ? geometry::d2_distance(a.d2, b.d2) : 2.0f;
    return d2 + glm::length(box_proportions(a) - box_proportions(b));
}

float model_shape_distance(const database::Model& a, const database::Model& b, const std::vector<std::string>& labels) {
    if (labels.empty()) return 0.0f;
    float sum = 0.0f;
    for (const std::string& label : labels) {
        std::vector<int> pa = a.parts_labelled(label), pb = b.parts_labelled(label);
        sum += (pa.empty() || pb.empty()) ? 2.0f : part_shape_distance(a.parts[size_t(pa[0])], b.parts[size_t(pb[0])]);
    }
    return sum / float(labels.size());
}

int style_agreement(const nlohmann::json& a, const nlohmann::json& b) {
    int n = 0;
    for (auto& [key, value] : a.items())
        if (b.contains(key) && b[key] == value) ++n;
    return n;
}

}  // namespace s2d::evaluation
