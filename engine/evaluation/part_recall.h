#pragma once
// Part recall: the standard measure of sketch-based retrieval (docs/evaluation.md). Parts are
// drawn at random from every class; each is sketched by the simulated person (human_sketch.h)
// from a few views at several noise levels, and queried without context; reported is where
// the sketched part itself (or its mirrored other side) ranks among the candidates of its
// label: recall@1, recall@10 and
// the mean reciprocal rank, per class and noise level, with bootstrap intervals. Unlike the
// clicks experiment, the figure does not depend on how many acceptable parts a collection
// happens to hold.
//
// The same sketches are then queried with context, paired. The context is not the model's
// own other parts: those would make Eq. 1's style term compare each placed part with itself
// (s(c(p'), c(theta_M(p'))) = 1 for the sketched part's model) and put it first whatever the
// sketch. It is the other parts of the model most alike the sketched part's own (most
// recorded style attributes shared on a generated collection, then the least D2 and box
// distance over the placed labels; that distance alone on real data), the design a user would
// have placed before sketching this part; that model is held out of the results, with and
// without context. Context helps when the sketched part fits a design like its own better
// than the other candidates do, and can as well hurt.
#include <map>
#include <string>
#include <vector>

#include "engine/evaluation/bootstrap.h"
#include "engine/evaluation/human_sketch.h"
#include "engine/image/png.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::evaluation {

struct RecallParams {
    std::vector<float> levels = {0.0f, 0.5f, 1.0f, 2.0f};  // noise levels of the sketch model
    int parts_per_class = 60;                              // sketched parts per class, drawn at random (0: every part)
    int views_per_part = 2;                                // canvas views each part is sketched on, drawn at random
    // The canvas views drawn are those people sketch from: near eye level or above, not from
    // below; any direction in that band (uniform on the sphere), so the precomputed view a
    // query is matched in is up to half the lattice's spacing off the canvas, as in the studio.
    float min_elevation_deg = -15.0f, max_elevation_deg = 60.0f;
    // Canvases at the precomputed views of the band instead (what is left is the sketch's own
    // error: the lattice's spacing taken out).
    bool canvas_at_views = false;
    HumanSketchParams sketch;                            // its level is set to each of `levels`
    double lambda1 = 0.5, lambda2 = 0.5;                 // the weights of the context terms, with context
    int nearby_views = retrieval::Query{}.nearby_views;  // views the sketch term takes the best of
    retrieval::ContextScoring scoring;
    uint64_t seed = 1;
    int bootstrap_resamples = 2000;
};

// One sketch of one part, ranked without and with context (1 is first; 0: the part is not
// among the candidates, its drawing sharing no word with the sketch).
struct RecallQuery {
    database::ObjectClass object_class = database::ObjectClass::Chair;
    uint32_t model = 0, part = 0;
    glm::vec3 canvas_direction{0.0f, 0.0f, 1.0f};  // toward the camera of the canvas sketched on
    int view = 0;                                  // the precomputed view nearest it
    uint32_t context_model = 0;                    // the model whose other parts are placed, held out
    int rank_alone = 0, rank_in_context = 0;
    retrieval::PartRef first_alone;  // the first candidate without context (held-out model skipped)
    // Parts of other models the clicks experiment's user would accept in its place
    // (rebuild.h close_enough, its tolerances calibrated as there): how many near twins it has.
    int stand_ins = 0;
};

struct RecallLevel {
    float level = 0.0f;
    std::vector<RecallQuery> queries;  // the same parts and views at every level, in one order
    int no_line = 0;                   // sketches left out because the part shows no line from their view
};

struct RecallResult {
    std::vector<RecallLevel> levels;
    int without_context_model = 0;  // parts left out: their class has no other model
};

// Needs a database with views; draws its sketches on every thread.
RecallResult evaluate_recall(const retrieval::RetrievalIndex& index, const RecallParams& params);

// One class at one noise level: recall@1, recall@10 and MRR without and with context, and the
// paired differences (with context minus without), each with its bootstrap 95% interval.
struct RecallSummary {
    int queries = 0;
    MeanInterval at1, at10, mrr;
    MeanInterval at1_context, at10_context, mrr_context;
    MeanInterval at1_gain, at10_gain, mrr_gain;
    int median_stand_ins = 0;
};
// class -> one summary per level, in the order of params.levels
std::map<database::ObjectClass, std::vector<RecallSummary>> summarise_recall(const RecallResult& r,
                                                                             const RecallParams& params);

// | class | noise | sketches | stand-ins | recall@1 | recall@10 | MRR | ... with context | recall@1 gain |
std::string recall_markdown(const RecallResult& r, const RecallParams& params);
// Recall@10 against noise, a line per class, in two panels: the sketch alone, with context.
void write_recall_plot(const std::string& path, const RecallResult& r, const RecallParams& params);

// What the sketch term compares, for the first `per_class` sketches of each class at the noise
// level r.levels[level] (drawn again from `params`): a row each of the normalised sketch, the
// sketched part's own drawing from the query view, and the first candidate's drawing from it.
image::Image8 recall_gallery(const retrieval::RetrievalIndex& index, const RecallResult& r, const RecallParams& params,
                             size_t level, int per_class);

}  // namespace s2d::evaluation
