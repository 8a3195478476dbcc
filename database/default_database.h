#pragma once
// The embedded default database: the generator's collection, analysed like any import, built
// on first use and cached (XDG cache folder), so a fresh machine needs no download.
#include <filesystem>
#include <functional>

#include "database/generator.h"
#include "database/part_cutting.h"
#include "database/store.h"

namespace s2d::database {

// Called after each model: (models done, models in all).
using Progress = std::function<void(size_t, size_t)>;

// Generates and analyses the collection (no files written).
Database build_default_database(const GeneratorParams& generator, const AnalysisParams& analysis = {},
                                const Progress& progress = {});

// One generated model as a database model (its pieces merged, labels from node names).
Model analyse_generated(const GeneratedModel& g, const AnalysisParams& analysis);

}  // namespace s2d::database
