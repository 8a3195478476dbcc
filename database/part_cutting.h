#pragma once
// A labelled mesh becomes a model of parts, with the relations the online system reads off it
// (paper, "Preprocessing"): the global reflection plane, the pieces of each part, symmetric
// pairs split into two parts with counterparts (R3), self-symmetric parts (R2), OBBs, and
// contact points between touching parts.
#include <string>
#include <vector>

#include "engine/database/model.h"

namespace s2d::database {

struct AnalysisParams {
    size_t model_samples = 6000;       // surface samples of the whole model
    size_t part_samples = 1500;        // per part
    size_t d2_pairs = 20000;           // point pairs of each part's shape distribution (D2)
    float symmetry_threshold = 0.02f;  // mirror error / model diagonal that still counts as symmetric
    float contact_distance = 0.01f;    // parts closer than this (x diagonal) touch
    int max_contact_points = 12;       // representative points kept per contact
    uint64_t seed = 1;
};

// Labels whose pieces come as mirrored pairs that are placed one side at a time: chair
// armrests, airplane wings, horizontal tails and engines, bird wings, vase handles.
bool is_paired_label(ObjectClass c, const std::string& label);

// `mesh` must already be in the model frame; `face_labels` holds every face's project label.
Model cut_into_parts(const geometry::Mesh& mesh, const std::vector<std::string>& face_labels, ObjectClass c,
                     const std::string& name, const std::string& source, const AnalysisParams& params = {});

// Rotates by the frame, centres the bounding box on the origin and scales to unit diagonal;
// returns the scale applied.
float normalize_into_frame(geometry::Mesh& mesh, const glm::mat3& rotation);

}  // namespace s2d::database
