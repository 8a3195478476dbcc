#pragma once
// The paper's retrieval-accuracy experiment (section "Context-based part retrieval"),
// reproduced on a generated collection (docs/evaluation.md): scenarios drawn from models with
// enough parts, each querying one part by a simulated sketch with the model's other parts
// placed as context (at least `min_context`); the model itself is held out of the results.
// The "consistent list" comes from the generator's styles, not from the retrieval code: the
// ten parts of the queried label whose models share most style attributes with the scenario's
// model. A scenario is accurate when 3 or more of the top 10 are in it.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/evaluation/simulated_sketch.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

struct AccuracyParams {
    int scenarios_per_group = 20;
    int min_context = 3;
    std::vector<std::pair<double, double>> lambdas = {{0, 0}, {0, 0.5}, {0, 1}, {0.5, 0}, {0.5, 0.5}, {0.5, 1}, {1, 0}, {1, 0.5}, {1, 1}};
    int top = 10;
    int needed = 3;
    SketchModel sketch;
    uint64_t seed = 1;
};

struct AccuracyResult {
    // class group -> (lambda1, lambda2) -> share of accurate scenarios
    std::map<int, std::map<std::pair<double, double>, double>> rate;
    std::map<int, int> scenarios;
};

// Needs a database with views and the generator's styles in its meta ("styles").
AccuracyResult evaluate_accuracy(const retrieval::RetrievalIndex& index, const AccuracyParams& params);

// The report: a Markdown table, and a bar chart PNG of the rates.
std::string accuracy_markdown(const AccuracyResult& r, const AccuracyParams& p);
void write_accuracy_plot(const std::string& path, const AccuracyResult& r, const AccuracyParams& p);

}  // namespace s2d::evaluation
