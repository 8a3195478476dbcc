#pragma once
// The paper's clicks experiment (Table "average clicks") and response times (Table "Response
// time"), by a simulated user who rebuilds held-out models (docs/evaluation.md): for each part
// of a target model, in the model's order (the second of a mirrored pair is left to rule R3),
// the user sketches the part as a person would (human_sketch.h: from a view a few degrees off,
// proportions off, outline first, most interior lines left out) over the canvas's fixed
// three-quarter view, stroke by stroke, then looks through the candidates in rank order,
// selecting each one temporarily (a click) until one is close enough to the target's part:
// same label, D2 distributions within `d2_tolerance` (L1), box proportions within
// `shape_tolerance`, and on a generated collection the same recorded style variant. Parts of
// the target model itself are held out (skipped, no click). If none of the first `browse`
// candidates passes, the user has clicked `browse` times (the part is "capped") and keeps the
// geometrically closest of them. The design grows through a real session, so placed parts are
// the context of every later retrieval. Before sketching a part the user may take one of the
// session's suggestions (the parts it offers next to those placed), as the paper's users
// could: each suggestion of the part's label looked at is a click, and one close enough is
// taken without a sketch.
//
// Runs are paired: every (target, part, trial) gets the same sketch under every lambda
// setting, so the lambdas' difference is measured design by design, with a bootstrap interval.
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "engine/evaluation/human_sketch.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

using Lambdas = std::pair<double, double>;

struct RebuildParams {
    int designs_per_class = 5;  // target models per class (0: every eligible model)
    int trials = 1;             // sketches of each design (seeds), each run under every lambda
    std::vector<Lambdas> lambdas = {{0.0, 0.0}, {0.5, 0.5}};
    HumanSketchParams sketch;  // level 0: exact traces of the parts' drawings
    size_t browse = 20;
    float d2_tolerance = 0.3f;
    float shape_tolerance = 0.25f;
    bool match_style = true;  // where the database records the generator's styles
    // Without recorded styles (real data) the D2 tolerance is calibrated so that about this
    // share of same-label part pairs of different models pass (0: keep d2_tolerance).
    float calibrated_pass_fraction = 0.2f;
    bool take_suggestions = true;
    retrieval::ContextScoring scoring;                   // the reading of Eq. 1's context terms the sessions use
    int nearby_views = retrieval::Query{}.nearby_views;  // the sessions' sketch term: best of this many views
    float azimuth = 30.0f, elevation = 20.0f;
    uint64_t seed = 1;
    int bootstrap_resamples = 2000;
};

// One rebuild of one target with one sketch seed under one lambda setting.
struct DesignRun {
    uint32_t model = 0;
    int trial = 0;
    int parts = 0;  // parts sketched
    int clicks = 0;
    int capped = 0;     // parts where none of the first `browse` candidates passed
    int suggested = 0;  // parts taken from the suggestions, unsketched
    int excess() const { return clicks - parts; }
};

struct RebuildResult {
    // class -> lambdas -> one run per (target, trial), in the same order for every lambda
    std::map<database::ObjectClass, std::map<Lambdas, std::vector<DesignRun>>> runs;
    // Per class group, over every part of the runs with the last lambdas: retrieval (the last
    // stroke's sketch encoding and Eq. 1) and assembly (fit, placement, snapping, stitching), ms.
    std::map<int, std::vector<double>> retrieval_ms, assembly_ms;
    std::map<int, int> group_parts;
    float d2_tolerance = 0.0f;  // the acceptance test used (calibrate_acceptance)
    bool calibrated = false;
    double pass_fraction = 0.0;  // share of same-label pairs of different models it accepts
};

RebuildResult evaluate_rebuilds(const retrieval::RetrievalIndex& index, const RebuildParams& params);

// The acceptance test a run uses: on a collection without recorded styles, the D2 tolerance
// that lets `calibrated_pass_fraction` of same-label pairs of different models pass; and the
// share of such pairs that pass with it (with styles: the share that pass geometry and style).
struct Acceptance {
    float d2_tolerance = 0.0f;
    bool calibrated = false;
    double pass_fraction = 0.0;
    size_t pairs = 0;
};
Acceptance calibrate_acceptance(const database::Database& db, const RebuildParams& params);

// The mean of `with` - `without` over paired runs (excess clicks), and its bootstrap 95%
// interval (resampling the pairs).
struct PairedDifference {
    double mean = 0.0, low = 0.0, high = 0.0;
    double relative = 0.0;  // mean / the mean excess clicks of `without` (0 when that is 0)
};
PairedDifference paired_difference(const std::vector<DesignRun>& without, const std::vector<DesignRun>& with,
                                   int resamples, uint64_t seed);
// Lambdas `i`'s paired difference from the first lambdas in one class's runs, with the
// bootstrap seed every table and plot uses for that pair, so they all print the same interval.
PairedDifference lambda_difference(const std::map<Lambdas, std::vector<DesignRun>>& runs, const RebuildParams& p,
                                   size_t i);

// Markdown tables: clicks per class and lambdas (mean clicks, excess clicks, capped parts, and
// each lambda's paired difference from the first); response times per class group (median
// and 95th percentile).
std::string clicks_markdown(const RebuildResult& r, const RebuildParams& p);
std::string timing_markdown(const RebuildResult& r, const database::Database& db);

// Whether `candidate` is close enough to `target` for the simulated user (the test above);
// the styles are the two models' recorded styles, or nullptr (geometry alone).
bool close_enough(const database::Part& candidate, const database::Part& target, const RebuildParams& p,
                  const nlohmann::json* candidate_style = nullptr, const nlohmann::json* target_style = nullptr);

}  // namespace s2d::evaluation
