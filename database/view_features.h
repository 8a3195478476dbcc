#pragma once
// The offline build's matching data (paper, "Preprocessing" and "Part retrieval"): for every
// part, the visual words of its suggestive-contour drawing from each view-sphere direction
// (the sketch term), and from its category's common view in both orientations, whole (the
// style term) and inside the centre window (the detail term); the three vocabularies; and the
// common view of every category (the shortest principal axis of the category's averaged
// shape, both orientations).
#include <array>
#include <filesystem>
#include <functional>
#include <map>
#include <string>
#include <vector>

#include "database/model.h"
#include "engine/contours/contour_params.h"
#include "engine/features/galf.h"
#include "engine/features/normalize.h"
#include "engine/index/term_index.h"

namespace s2d::database {

struct ViewBuildParams {
    int views = 169;
    contours::ContourParams contours;
    features::NormalizeParams normalize;
    features::GalfParams galf;
    int vocabulary_words = 2500;
    size_t vocabulary_samples = 1000000;  // features sampled to train each vocabulary
    int kmeans_iterations = 10;
    uint64_t seed = 1;
    // Where finished work is kept while building (empty: nowhere). A build that is killed and
    // run again with the same folder and parameters reuses its vocabularies and every part
    // already described, instead of redoing them.
    std::filesystem::path work_dir;
};

struct ViewBuildReport {
    size_t parts_described = 0;    // parts drawn and described in this run
    size_t parts_reused = 0;       // parts taken from the work folder
    int vocabularies_trained = 0;  // the others came from the work folder
};

// The words of one drawing (one per kept keypoint), in the vocabulary of its term.
using Words = std::vector<uint16_t>;

struct PartWords {
    std::vector<Words> sketch;        // one per view-sphere direction
    std::array<Words, 2> style;       // common view, both orientations
    std::array<Words, 2> detail;      // centre window of the same two drawings
};

struct ViewData {
    ViewBuildParams params;
    std::map<std::string, glm::vec3> common_view;           // by label
    std::array<index::Vocabulary, index::kTermCount> vocabularies;
    std::vector<std::vector<PartWords>> words;              // [model][part]
};

using BuildProgress = std::function<void(const std::string& stage, size_t done, size_t total)>;

// Every label's common view direction over `models`.
std::map<std::string, glm::vec3> common_views(const std::vector<Model>& models);

ViewData build_view_data(const std::vector<Model>& models, const ViewBuildParams& params, const BuildProgress& progress = {},
                         ViewBuildReport* report = nullptr);

// Serialised form for the .s2db "views" section.
std::vector<uint8_t> encode_view_data(const ViewData& data);
ViewData decode_view_data(const std::vector<uint8_t>& bytes, const std::string& origin);

}  // namespace s2d::database
