// Response time of one part retrieval (the paper's Table "Response time", retrieval column):
// a sketch described as the session describes it (retrieval::SketchEncoder: normalisation,
// thinning, GALF and word assignment with the database's own drawing parameters, TF-IDF), then
// Eq. 1 over the reduced search space, on a generated database the benchmark builds (seeded; --benchmark_filter as
// usual). Settings: 150 models, 32 views, 600 words: the reduced evaluation database of docs/evaluation-results.md.
// Each case once with the sketch matched in the nearest view alone and once as the best of the 3 nearest.
#include <benchmark/benchmark.h>

#include "database/default_database.h"
#include "database/view_build.h"
#include "engine/contours/view_sphere.h"
#include "engine/evaluation/human_sketch.h"
#include "engine/retrieval/retrieval.h"
#include "engine/retrieval/sketch_encoder.h"

namespace {

using namespace s2d;

struct Fixture {
    database::Database db;
    std::unique_ptr<retrieval::RetrievalIndex> index;
    std::unique_ptr<retrieval::SketchEncoder> encoder;
    std::vector<features::Sketch> sketches;  // simulated sketches of chair backs
    std::vector<retrieval::PartRef> placed;  // a seat and legs to stand as context
};

Fixture& fixture() {
    static Fixture f = [] {
        Fixture x;
        database::GeneratorParams g;
        g.count = 150;
        x.db = database::build_default_database(g);
        database::ViewBuildParams p;
        p.views = 32;
        p.vocabulary_words = 600;
        p.vocabulary_samples = 300000;
        x.db.views = database::build_view_data(x.db.models, p);
        x.index = std::make_unique<retrieval::RetrievalIndex>(x.db);
        x.encoder = std::make_unique<retrieval::SketchEncoder>(*x.index);
        contours::ViewSphere sphere(32);
        for (uint32_t m = 0; m < x.db.models.size() && x.sketches.size() < 16; ++m) {
            const database::Model& model = x.db.models[m];
            if (model.object_class != database::ObjectClass::Chair) continue;
            for (uint32_t k = 0; k < model.parts.size(); ++k) {
                if (model.parts[k].label != "back") continue;
                assembly::CanvasView canvas;
                canvas.frame = sphere[5];
                x.sketches.push_back(evaluation::human_sketch(model.parts[k].mesh, canvas, {}, m));
            }
            if (x.placed.empty())
                for (uint32_t k = 0; k < model.parts.size(); ++k)
                    if (model.parts[k].label == "seat" || model.parts[k].label == "legs") x.placed.push_back({m, k});
        }
        return x;
    }();
    return f;
}

void BM_retrieve_part(benchmark::State& state, bool with_context) {
    Fixture& f = fixture();
    const contours::ViewSphere sphere(32);
    retrieval::QuerySettings settings;
    settings.nearby_views = int(state.range(0));
    size_t i = 0;
    for (auto _ : state) {
        const features::Sketch& sketch = f.sketches[i++ % f.sketches.size()];
        const retrieval::Query q = retrieval::canvas_query(
            *f.index, database::ObjectClass::Chair, "back", f.encoder->encode(sketch), sphere[5].toward_camera,
            with_context ? f.placed : std::vector<retrieval::PartRef>{}, settings);
        benchmark::DoNotOptimize(retrieval::retrieve(*f.index, q).data());
    }
    state.counters["parts"] = double(f.index->part_count());
}

}  // namespace

// The argument: how many views nearest the query's the sketch term takes the best of (1: the
// nearest alone; 3: the default).
BENCHMARK_CAPTURE(BM_retrieve_part, sketch_only, false)->Arg(1)->Arg(3)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK_CAPTURE(BM_retrieve_part, with_seat_and_legs, true)
    ->Arg(1)
    ->Arg(3)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime();
BENCHMARK_MAIN();
