#pragma once
// The paper's retrieval-accuracy experiment (section "Context-based part retrieval"),
// reproduced on a generated collection (docs/evaluation.md): scenarios drawn from models with
// enough parts, each querying one part by a simulated sketch (human_sketch.h, from a random
// view of the sphere, the clicks experiment's model) with the model's other parts
// placed as context (at least `min_context`); the model itself is held out of the results.
// The "consistent list" is made without the retrieval code: on a generated collection, the ten
// parts of the queried label whose models share most of the generator's style attributes with
// the scenario's model; on real data (no styles recorded), the ten whose models' parts of the
// placed labels are geometrically most alike the scenario model's (part_similarity.h). A
// scenario is accurate when 3 or more of the top 10 are in it.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/evaluation/human_sketch.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

struct AccuracyParams {
    int scenarios_per_group = 20;
    int min_context = 3;
    std::vector<std::pair<double, double>> lambdas = {{0, 0},   {0, 0.5}, {0, 1},   {0.5, 0}, {0.5, 0.5},
                                                      {0.5, 1}, {1, 0},   {1, 0.5}, {1, 1}};
    int top = 10;
    int needed = 3;
    HumanSketchParams sketch;  // the clicks experiment's sketch model (rebuild.h)
    retrieval::ContextScoring scoring;
    int nearby_views = retrieval::Query{}.nearby_views;
    uint64_t seed = 1;
};

struct AccuracyResult {
    // class group -> (lambda1, lambda2) -> share of accurate scenarios
    std::map<int, std::map<std::pair<double, double>, double>> rate;
    std::map<int, int> scenarios;
};

// Needs a database with views; uses the generator's styles (meta "styles") when present.
AccuracyResult evaluate_accuracy(const retrieval::RetrievalIndex& index, const AccuracyParams& params);

// The report: a Markdown table, and a bar chart PNG of the rates.
std::string accuracy_markdown(const AccuracyResult& r, const AccuracyParams& p);
// Its first two lines: class group, scenarios and a column per (lambda1, lambda2).
std::string accuracy_table_header(const AccuracyParams& p);
void write_accuracy_plot(const std::string& path, const AccuracyResult& r, const AccuracyParams& p);

}  // namespace s2d::evaluation
