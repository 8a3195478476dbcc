// The stages of a sharded build that are not `s2d build` itself (database/shards.h):
//   s2d vocabularies SOURCES... --out V.s2dvs   the vocabulary set, trained on a seeded sample
//   s2d merge SHARD.s2db... --out X.s2db       the shards as one database
// Between them, `s2d build SOURCES... --vocabularies V.s2dvs --shard K/N --out shard-K.s2db`.
#include <cstdio>
#include <memory>

#include "database/shards.h"
#include "engine/io/atomic_file.h"
#include "ui/cli/build_options.h"
#include "ui/cli/commands.h"
#include "ui/cli/progress.h"

namespace s2d::cli {
namespace {

struct VocabularyOptions {
    SourceOptions sources;
    ViewOptions views;
    std::string out;
    size_t sample = 300;
    uint64_t seed = 1;
};

int run_vocabularies(const VocabularyOptions& o, const GlobalOptions& global) {
    const gpu::Backend backend = gpu::parse_backend(o.views.backend);
    database::BuildRequest request = build_request(o.sources, o.views);
    request.selection.seed = o.seed;
    std::unique_ptr<gpu::Context> device = build_device(backend, global);
    request.backends = {backend, device.get()};
    database::BuildReport report;
    StageProgress progress;
    database::VocabularySet set = database::build_vocabulary_set(request, o.sample, std::ref(progress), &report);
    progress.finish();
    database::write_vocabulary_set(o.out, set);
    for (const std::string& w : report.warnings) std::fprintf(stderr, "s2d: warning: %s\n", w.c_str());
    for (const auto& s : set.collection["sources"])
        std::printf("%s: %zu of %zu models sampled (%s)\n", s["path"].get<std::string>().c_str(),
                    s["sampled"].get<size_t>(), s["listed"].get<size_t>(), s["kind"].get<std::string>().c_str());
    if (!report.views.backends.empty()) std::printf("feature stages: %s\n", report.views.backends.c_str());
    std::printf("collection %s; vocabularies %s (%d words each); wrote %s\n",
                set.collection["id"].get<std::string>().c_str(), database::vocabulary_set_id(set).c_str(),
                set.trained.params.vocabulary_words, o.out.c_str());
    return 0;
}

}  // namespace

void add_shard_commands(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto v = std::make_shared<VocabularyOptions>();
    CLI::App* vocab = app.add_subcommand(
        "vocabularies", "Train the vocabulary set of a sharded build on a seeded sample of the collection");
    add_source_options(vocab, v->sources);
    vocab->add_option("--out", v->out, "vocabulary set to write (atomically), e.g. V.s2dvs")->required();
    add_view_options(vocab, v->views);
    vocab->add_option("--sample", v->sample, "models of each source to train on, picked at random")
        ->capture_default_str();
    vocab->add_option("--seed", v->seed, "seed of the sample")->capture_default_str();
    vocab->callback([v, &global, &action] { action = [v, &global] { return run_vocabularies(*v, global); }; });

    auto shards = std::make_shared<std::vector<std::string>>();
    auto out = std::make_shared<std::string>();
    CLI::App* merge = app.add_subcommand("merge", "Join the shards of a sharded build into one database");
    merge->add_option("shards", *shards, "shard databases (s2d build --shard K/N), each once")->required();
    merge->add_option("--out", *out, "database file to write (atomically)")->required();
    merge->callback([shards, out, &action] {
        action = [shards, out] {
            std::vector<std::filesystem::path> paths(shards->begin(), shards->end());
            database::MergeReport report;
            database::Database db = database::merge_shards(paths, std::string("s2d ") + S2D_VERSION, &report);
            database::write_database(*out, db);
            std::printf("merged %zu shards: %zu models in %.1f s; wrote %s\n", paths.size(), report.models,
                        report.seconds, out->c_str());
            return 0;
        };
    });
}

}  // namespace s2d::cli
