#pragma once
// What sketching gets from a database still building (database/progressive_build.h), against
// the finished file: the early database of a class group is the finished file's models and
// vocabularies with words for that group's parts only, which is exactly what a first run
// hands over when that group is the first to finish. Its retrieval differs from the file's
// only through the TF-IDF weights, counted over fewer drawings; this measures by how much,
// with the paper's accuracy experiment on the same scenarios.
#include <string>

#include "engine/evaluation/accuracy.h"

namespace s2d::evaluation {

database::Database early_database(const database::Database& finished, int group);

struct EarlyDatabaseResult {
    AccuracyResult finished;  // on the finished file
    AccuracyResult early;     // each group on its own early database (the same scenarios)
};

EarlyDatabaseResult evaluate_early_databases(const retrieval::RetrievalIndex& finished, const AccuracyParams& params);
std::string early_databases_markdown(const EarlyDatabaseResult& r, const AccuracyParams& params);

}  // namespace s2d::evaluation
