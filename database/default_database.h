#pragma once
// The embedded default database: the generator's collection, analysed like any import, built
// on first use and cached (XDG cache folder), so a fresh machine needs no download.
#include <filesystem>
#include <functional>
#include <map>

#include "database/generator.h"
#include "database/part_cutting.h"
#include "engine/database/store.h"

namespace s2d::database {

// Called after each model: (models done, models in all).
using Progress = std::function<void(size_t, size_t)>;

struct GeneratedCollection {
    std::vector<Model> models;
    std::map<std::string, nlohmann::json> styles;  // by model name: the generator's truth
};

// Generates and analyses the collection, in parallel (no files written).
// `places`: only the models at these indices, in this order (nullptr: every one).
GeneratedCollection analyse_generated_collection(const GeneratorParams& generator, const AnalysisParams& analysis = {},
                                                 const Progress& progress = {},
                                                 const std::vector<size_t>* places = nullptr);

// The collection as a database without views, through the build driver (database/build.h).
Database build_default_database(const GeneratorParams& generator, const AnalysisParams& analysis = {},
                                const Progress& progress = {});

// One generated model as a database model (its pieces merged, labels from node names).
Model analyse_generated(const GeneratedModel& g, const AnalysisParams& analysis);

}  // namespace s2d::database
