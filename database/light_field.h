#pragma once
// The Light Field Descriptor of Chen et al. 2003, "On visual similarity based 3D model
// retrieval" (Eurographics), and the representative model of a class: the model nearest the
// class's centre in LFD space (paper, "Preprocessing").
//
// Silhouettes from the 10 view directions of half a dodecahedron's 20 vertices (the other
// half sees the same silhouettes mirrored), each described by 35 Zernike moment magnitudes
// (orders 1..10, m >= 0, n - m even) and 10 Fourier coefficients of the silhouette's
// centroid-distance curve, both invariant to the silhouette's position and scale.
// Chen et al. search the 60 rotations of the dodecahedron to align two models; models in an
// s2d database already share one frame (upright, facing +z), so views are compared in place.
#include <map>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/database/model.h"

namespace s2d::database {

struct LightField {
    std::vector<std::vector<float>> views;  // 10 views x (35 Zernike + 10 Fourier) values
};

LightField light_field(const Model& model, int image_size = 128);

// Sum over views of the L1 distance of their descriptors.
float light_field_distance(const LightField& a, const LightField& b);

// Per class: the index into `models` of the model with the least summed LFD distance to the
// others of its class.
std::map<ObjectClass, size_t> representatives(const std::vector<Model>& models, const std::vector<LightField>& fields);

// The light fields of every model, in parallel.
std::vector<LightField> light_fields(const std::vector<Model>& models);

// Each class's representative model by name, as the database's meta records them: from the
// models' light fields, computed here or given (a shard's, database::Database::light_fields).
std::map<ObjectClass, std::string> class_representatives(const std::vector<Model>& models);
std::map<ObjectClass, std::string> class_representatives(const std::vector<Model>& models,
                                                         const std::vector<LightField>& fields);

// A light field as the flat values a shard stores (views one after another), and back.
std::vector<float> flatten(const LightField& field);
LightField light_field_from(const std::vector<float>& values);

}  // namespace s2d::database
