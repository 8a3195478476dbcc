#pragma once
// The embedded default database as commands use it: cached under cache_directory(), built on
// first use with the given view parameters (the paper's by default).
#include <filesystem>
#include <functional>
#include <memory>

#include "engine/database/growing_database.h"
#include "engine/database/store.h"

namespace s2d::cli {

std::filesystem::path default_database_path();
database::Database load_or_build_default_database(bool rebuild, const database::ViewBuildParams& views = {});

// The default database as sketching uses it without waiting for all of it: the cached file
// when there is one, else a build on its own thread (database/progressive_build.h), `first`'s
// class group first, resuming what an earlier run left. `progress` gets the build's stages.
std::unique_ptr<database::GrowingDatabase> open_default_database(
    database::ObjectClass first,
    std::function<void(const std::string& stage, size_t done, size_t total)> progress = {});

// What a caller prints as it stops a build it started: the classes usable so far and that the
// next run goes on from there (empty when the database was complete).
std::string unfinished_build_summary(const database::GrowingDatabase& db);

}  // namespace s2d::cli
