#pragma once
// The offline build as one library call (paper, "Preprocessing"): import and analyse every
// source, find the class representatives, draw and describe every part, and write one .s2db
// file atomically. The command line only parses options and prints; `s2d build` and the
// default database both come through here.
#include <filesystem>
#include <functional>
#include <memory>
#include <stop_token>
#include <string>
#include <vector>

#include "database/part_cutting.h"
#include "database/sources.h"
#include "database/view_build.h"
#include "database/vocabulary_set.h"
#include "engine/database/store.h"

namespace s2d::database {

// How a build that someone is waiting on runs (view_build.h's schedule, one level up): the
// group wanted first, a stop, and each class group's database as soon as it is usable.
struct BuildSchedule {
    std::function<void(const std::vector<Model>& models)> imported;  // once every source is analysed
    std::function<int()> wanted_group;                               // as ViewBuildSchedule
    std::function<void(size_t model)> part_finished;                 // as ViewBuildSchedule
    // The database so far: every model, and the words of every finished group's parts
    // (Database::described). Never written to a file.
    std::function<void(int group, std::shared_ptr<const Database> so_far)> group_ready;
    std::stop_token stop;
};

struct BuildRequest {
    std::vector<SourceRequest> sources;
    std::filesystem::path overrides;  // orientation overrides file (empty: none)
    AnalysisParams analysis;
    ViewBuildParams views;       // views.views == 0: models only, no matching data
    ViewBuildBackends backends;  // where the feature stages run (not part of the result)
    BuildSchedule schedule;      // order, stop and early groups (not part of the result)
    std::string created_by;      // recorded in the database, e.g. "s2d 0.5.0"
    // The file build() writes. While it builds, finished work waits in OUT.partial/, so a build
    // killed and run again resumes there; the folder goes once the file is written.
    std::filesystem::path out;
    // Which models of every source (default: all). With shards > 1 the database is a shard of a
    // sharded build (database/shards.h) and records which (BuildMeta::shard).
    ModelSelection selection;
    // Describe with these (s2d vocabularies) instead of training vocabularies on this build's own
    // drawings; its parameters must be `views`. Required for a shard.
    const VocabularySet* vocabularies = nullptr;
};

struct BuildReport {
    std::vector<std::string> warnings;
    std::vector<SourceRecord> sources;
    ViewBuildReport views;
    std::filesystem::path resumed_from;  // set when earlier work was reused
};

// In memory: imports, analyses and (with views) draws and describes; `work_dir` as in
// build_view_data. Throws naming the source and what is wrong.
Database build_database(const BuildRequest& request, const std::filesystem::path& work_dir = {},
                        const BuildProgress& progress = {}, BuildReport* report = nullptr);

// build_database() with request.out's resume folder, then the file written atomically.
Database build(const BuildRequest& request, const BuildProgress& progress = {}, BuildReport* report = nullptr);

std::filesystem::path resume_folder(const std::filesystem::path& out);

// The collection a build reads, as one XXH3 in hex: every source's kind and model files in
// order (ImportedSource::listing, ::listed) and the analysis parameters. Shards and vocabulary
// sets record it, so a merge can tell a shard of another collection.
std::string collection_id(const std::vector<uint64_t>& listings, const std::vector<size_t>& listed,
                          const AnalysisParams& analysis);

// The analysis parameters as the database's meta records them.
nlohmann::json analysis_record(const AnalysisParams& analysis);

}  // namespace s2d::database
