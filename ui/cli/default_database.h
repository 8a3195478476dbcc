#pragma once
// The embedded default database as commands use it: cached under cache_directory(), built on
// first use with the given view parameters (the paper's by default).
#include <filesystem>

#include "engine/database/store.h"

namespace s2d::cli {

std::filesystem::path default_database_path();
database::Database load_or_build_default_database(bool rebuild, const database::ViewBuildParams& views = {});

}  // namespace s2d::cli
