#pragma once
// The build split into stages a scheduler runs (Slurm job arrays, Kubernetes Indexed Jobs;
// scripts/slurm/): one job trains the vocabularies on a seeded sample of the collection, N jobs
// each draw and describe one shard of the models with them (database/build.h with
// BuildRequest::selection and ::vocabularies), and one job merges the shards in the collection's
// order. The merged database equals the one-machine build of the same collection with the same
// vocabulary set: the same models in the same order, the same words, the same representatives.
#include <filesystem>
#include <string>
#include <vector>

#include "database/build.h"
#include "database/vocabulary_set.h"

namespace s2d::database {

// Imports `sample` models of every source (a seeded sample, request.selection.seed), and trains
// the common views and the three vocabularies on their drawings with request.views.
VocabularySet build_vocabulary_set(const BuildRequest& request, size_t sample, const BuildProgress& progress = {},
                                   BuildReport* report = nullptr);

struct MergeReport {
    double seconds = 0.0;
    size_t models = 0;
};

// The shards as one database, in the collection's order, with representatives over every model.
// Throws naming the file when a shard is not one, is given twice, is missing, or was built with
// other vocabularies, other parameters or from another collection than the first.
Database merge_shards(const std::vector<std::filesystem::path>& shards, const std::string& created_by,
                      MergeReport* report = nullptr);

}  // namespace s2d::database
