#pragma once
// How much a collection's models look like real ones. For each real model of a class: the
// Chamfer distance to the nearest model of the collection and to the nearest other real model,
// and per class the two measures of the point-cloud generation literature (Achlioptas et al.
// 2018, "Learning Representations and Generative Models for 3D Point Clouds"): minimum
// matching distance (MMD, the mean over real models of the distance to the nearest candidate)
// and coverage (COV, the share of real models that are the nearest real model of some
// candidate). Real against real is measured the same way, leaving each model out, so the
// collection's figures have a scale to be read against.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/labels.h"
#include "engine/database/model.h"

namespace s2d::evaluation {

// A model as surface samples: its parts joined, centred on its bounding box's centre and
// scaled to unit diagonal (the frame every s2d model is analysed in).
struct RealismShape {
    database::ObjectClass object_class = database::ObjectClass::Chair;
    std::string name;
    std::vector<glm::vec3> points;  // #samples
};

RealismShape realism_shape(const database::Model& model, size_t samples, uint64_t seed);

// Chamfer distance: the mean squared distance from each point of a to b's nearest, plus the
// same from b to a. Symmetric, zero for equal clouds.
double chamfer_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b);

struct RealismMatch {
    size_t real = 0;               // index into the real shapes
    size_t nearest_candidate = 0;  // index into the candidates (SIZE_MAX: none of the class)
    int quarter_turns = 0;         // the candidate turned about +y by this many quarter turns
    double to_candidate = 0.0;     // Chamfer distance to it
    size_t nearest_real = 0;       // the nearest other real model (SIZE_MAX: none)
    double to_real = 0.0;
};

struct RealismClass {
    database::ObjectClass object_class = database::ObjectClass::Chair;
    size_t real = 0, candidates = 0;
    double median_ratio = 0.0;  // median over real models of to_candidate / to_real
    double mmd_candidates = 0.0, mmd_real = 0.0;
    double cov_candidates = 0.0, cov_real = 0.0;
};

struct RealismResult {
    std::vector<RealismMatch> matches;  // one per real model that has a class mate
    std::vector<RealismClass> classes;  // classes with at least two real models and one candidate
};

// Candidates are compared with the real models of their class only, each turned about the up
// axis by 0-3 quarter turns (the orientation that fits best is kept), since importers may
// leave a model facing another way.
RealismResult measure_realism(const std::vector<RealismShape>& real, const std::vector<RealismShape>& candidates);

}  // namespace s2d::evaluation
