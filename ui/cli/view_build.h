#pragma once
// The view stage of a database build (contours, features, vocabularies) with a progress bar
// per stage and its work kept beside the output, shared by `s2d build` and the default
// database, so both resume a killed build where it stopped.
#include <filesystem>

#include "database/store.h"

namespace s2d::cli {

// Builds db.views and records the stage time and parameters in db.meta. Finished work waits
// in OUT.partial/ until the caller has written `out` and calls finish_view_build().
void build_views_with_progress(database::Database& db, const database::ViewBuildParams& params, const std::filesystem::path& out);
void finish_view_build(const std::filesystem::path& out);

}  // namespace s2d::cli
