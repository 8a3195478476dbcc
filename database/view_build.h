#pragma once
// The offline build's matching data (paper, "Preprocessing"): the common view of every label,
// every part drawn from the view sphere and from its label's common view, three vocabularies
// trained on those drawings' features, and every drawing's words, all through one
// features::Describer so the online side describes sketches the same way.
#include <filesystem>
#include <functional>
#include <map>
#include <stop_token>
#include <string>
#include <vector>

#include "engine/database/model.h"
#include "engine/database/view_data.h"
#include "engine/features/feature_backend.h"

namespace s2d::database {

struct ViewBuildReport {
    size_t parts_described = 0;    // parts drawn and described in this run
    size_t parts_reused = 0;       // parts taken from the work folder
    int vocabularies_trained = 0;  // the others came from the work folder
    std::string backends;          // where each feature stage ran (FeatureBackendChoice::summary)
    // Wall and CPU seconds (StageClock) of its passes: "vocabulary_drawings" (drawing and
    // describing the vocabularies' samples), "vocabulary_training" (k-means) and "words"
    // (every part drawn and described); a pass skipped on resume is absent.
    std::map<std::string, double> stage_seconds;
};

// Where the build's feature stages run (engine/features/feature_backend.h): Automatic
// measures each stage both ways on the build's own drawings and keeps the faster.
struct ViewBuildBackends {
    gpu::Backend requested = gpu::Backend::Automatic;  // as on the command line
    gpu::Context* context = nullptr;                   // without one, everything runs on the CPU
};

using BuildProgress = std::function<void(const std::string& stage, size_t done, size_t total)>;

// How a build that someone is waiting on runs (not part of the result: every part's words are
// the same in any order). The callbacks come from build threads (each callback one call at a
// time) and must not throw.
struct ViewBuildSchedule {
    // Asked before each part: the class group (database::class_group) to describe next; -1
    // (or a group already done): collection order.
    std::function<int()> wanted_group;
    // After every part (described or taken from the work folder): its model's index.
    std::function<void(size_t model)> part_finished;
    // Once per class group, as soon as all of its parts have words: the matching data so far,
    // with the words of every finished group's parts (the other parts' entries are empty).
    std::function<void(int group, const ViewData& so_far)> group_ready;
    // Looked at between parts and between k-means steps: the build then throws s2d::Stopped
    // (engine/io/stopped.h), its finished work kept in the work folder.
    std::stop_token stop;
};

// Every label's common view direction over `models`.
std::map<std::string, glm::vec3> common_views(const std::vector<Model>& models);

// `work_dir`: where finished work is kept while building (empty: nowhere). A build that is
// killed and run again with the same folder, parameters and models reuses its vocabularies and
// every part already described instead of redoing them.
// With a stage on the Vulkan device, parts are drawn on every thread and described a batch at
// a time, each term's drawings of the batch in one submission.
// `trained`: the common views and vocabularies to describe with, trained before (s2d
// vocabularies; its params must be `params`) instead of trained here from `models`.
ViewData build_view_data(const std::vector<Model>& models, const ViewBuildParams& params,
                         const std::filesystem::path& work_dir = {}, const BuildProgress& progress = {},
                         ViewBuildReport* report = nullptr, const ViewBuildBackends& backends = {},
                         const ViewBuildSchedule& schedule = {}, const ViewData* trained = nullptr);

// The first half alone: the common views over `models` and the three vocabularies trained on
// their drawings, as a ViewData without words (what a sharded build's shards all describe with).
ViewData train_vocabularies(const std::vector<Model>& models, const ViewBuildParams& params,
                            const BuildProgress& progress = {}, ViewBuildReport* report = nullptr,
                            const ViewBuildBackends& backends = {}, std::stop_token stop = {});

}  // namespace s2d::database
