#pragma once
// The paper's clicks experiment (Table "average clicks") and response times (Table "Response
// time"), by a simulated user who rebuilds held-out models (docs/evaluation.md): for each part
// of a target model, in the model's order (the second of a mirrored pair is left to rule R3),
// the user over-sketches the part from a fixed three-quarter view, stroke by stroke, then
// looks through the candidates in rank order, selecting each one temporarily (a click) until
// one is close enough to the target's part: same label, D2 distributions within
// `d2_tolerance` (L1) and box proportions within `shape_tolerance`. Parts of the target model
// itself are held out (skipped, no click). If none of the first `browse` candidates passes,
// the user has clicked `browse` times and keeps the geometrically closest of them. The design
// grows through a real session, so placed parts are the context of every later retrieval.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

struct RebuildParams {
    int designs_per_class = 5;
    std::vector<std::pair<double, double>> lambdas = {{0.0, 0.0}, {0.5, 0.5}};
    size_t browse = 20;
    float d2_tolerance = 0.3f;
    float shape_tolerance = 0.25f;
    float azimuth = 30.0f, elevation = 20.0f;
    uint64_t seed = 1;
};

struct RebuildResult {
    // class -> (lambda1, lambda2) -> mean clicks per design
    std::map<database::ObjectClass, std::map<std::pair<double, double>, double>> clicks;
    std::map<database::ObjectClass, int> designs;
    std::map<database::ObjectClass, int> parts;  // sketched parts per design, summed
    // Per class group, over every part of every run: retrieval (the last stroke's sketch
    // encoding and Eq. 1) and assembly (fit, placement, snapping, stitching), milliseconds.
    std::map<int, std::vector<double>> retrieval_ms, assembly_ms;
    std::map<int, int> group_parts;
};

RebuildResult evaluate_rebuilds(const retrieval::RetrievalIndex& index, const RebuildParams& params);

// Markdown tables: average clicks per class and lambdas; response times per class group
// (median and 95th percentile).
std::string clicks_markdown(const RebuildResult& r, const RebuildParams& p);
std::string timing_markdown(const RebuildResult& r, const database::Database& db);

// Whether `candidate` is close enough to `target` for the simulated user (the test above).
bool close_enough(const database::Part& candidate, const database::Part& target, const RebuildParams& p);

}  // namespace s2d::evaluation
