#pragma once
// Likeness of parts and models, the evaluation's stand-in for a person's judgement: on real
// data, D2 shape distributions (scale-free, Osada et al. 2002) and the proportions of the
// parts' boxes; on a generated collection, the styles the generator recorded. Never used by
// retrieval itself.
#include <glm/glm.hpp>
#include <nlohmann/json.hpp>

#include "engine/database/model.h"

namespace s2d::evaluation {

// Half extents of the part's OBB, longest first, over the longest.
glm::vec3 box_proportions(const database::Part& p);
// L1 distance of the D2 distributions plus the distance of the box proportions.
float part_shape_distance(const database::Part& a, const database::Part& b);
// How unlike two models are where they have the same labels: the mean part_shape_distance
// over the labels of `labels_of` (each label's first part), 2 for a label `other` lacks.
float model_shape_distance(const database::Model& labels_of, const database::Model& other,
                           const std::vector<std::string>& labels);

// How many attributes two recorded generator styles share (family and per-part variants).
int style_agreement(const nlohmann::json& a, const nlohmann::json& b);

}  // namespace s2d::evaluation
