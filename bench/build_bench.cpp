// The whole offline build of a small generated collection, stage by stage: import and
// analysis, light fields, the drawings the vocabularies are trained on, k-means, and every
// part's drawings and words. Each stage reports its wall seconds, its CPU seconds over all
// threads and so the cores it kept busy, and the build its drawings a second; set beside the
// kernels' own benchmarks (features_bench, contours_bench) they show what the build spends
// beyond its kernels.
//
//   build/bench/build_bench [--benchmark_filter=build/24]
// The collection: the generator's first N models (default 24 and 60), the paper's 169 views
// and 2,500 words, vocabularies trained on 200,000 features (the default database uses
// 1,000,000; k-means then costs about five times more).
#include <benchmark/benchmark.h>

#include <cstdio>

#include "database/build.h"
#include "database/default_database.h"

namespace {

using namespace s2d;

void BM_build(benchmark::State& state) {
    database::BuildRequest request;
    database::GeneratorParams generator;
    generator.count = int(state.range(0));
    request.sources.push_back({.generator = generator});
    request.views.vocabulary_samples = 200000;
    database::Database db;
    for (auto _ : state) db = database::build_database(request);
    size_t drawings = 0;
    for (const auto& model : db.views->words)
        for (const auto& part : model) drawings += part.sketch.size() + 4;
    const auto& stages = db.meta.stage_seconds;
    for (const char* stage :
         {"import_and_analysis", "light_fields", "vocabulary_drawings", "vocabulary_training", "words", "views"}) {
        auto wall = stages.find(stage), cpu = stages.find(std::string(stage) + "_cpu");
        if (wall == stages.end()) continue;
        state.counters[std::string(stage) + " s"] = wall->second;
        if (cpu != stages.end() && wall->second > 0.0)
            state.counters[std::string(stage) + " cores"] = cpu->second / wall->second;
    }
    state.counters["drawings"] = double(drawings);
    state.counters["drawings/s"] = double(drawings) / stages.at("views");
    state.counters["words drawings/s"] = double(drawings) / stages.at("words");
}

}  // namespace

BENCHMARK(BM_build)->Name("build")->Arg(24)->Arg(60)->Unit(benchmark::kSecond)->Iterations(1)->UseRealTime();
BENCHMARK_MAIN();
