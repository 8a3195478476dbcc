// s2d eval DB --out DIR: the paper's retrieval-accuracy experiment on a generated collection
// (docs/evaluation.md), written as report.md and accuracy.png.
#include <chrono>
#include <cstdio>
#include <filesystem>

#include "database/store.h"
#include "engine/evaluation/accuracy.h"
#include "engine/io/atomic_file.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct EvalOptions {
    std::string database;
    std::string out;
    evaluation::AccuracyParams accuracy;
};

int run(const EvalOptions& o) {
    database::Database db = database::read_database(o.database);
    if (!db.views) throw std::runtime_error(o.database + ": has no views (build it with --views N)");
    std::filesystem::path dir(o.out);
    prepare_output_dir(dir);
    retrieval::RetrievalIndex ix(db);
    auto t0 = std::chrono::steady_clock::now();
    evaluation::AccuracyResult r = evaluation::evaluate_accuracy(ix, o.accuracy);
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string table = evaluation::accuracy_markdown(r, o.accuracy);
    std::string report = "# s2d evaluation\n\nDatabase: `" + o.database + "` (" + std::to_string(db.models.size()) +
                         " models, " + std::to_string(db.views->params.views) + " views, " +
                         std::to_string(db.views->vocabularies[0].size()) + " words).\n\n## Retrieval accuracy\n\n"
                         "Share of scenarios with 3 or more of the top 10 in the consistent list (docs/evaluation.md), "
                         "per lambda1, lambda2:\n\n" + table + "\n![accuracy](accuracy.png)\n\nComputed in " +
                         std::to_string(int(s)) + " s.\n";
    io::write_file_atomically(dir / "report.md", report);
    evaluation::write_accuracy_plot((dir / "accuracy.png").string(), r, o.accuracy);
    std::printf("%s", table.c_str());
    std::printf("wrote %s and %s\n", (dir / "report.md").string().c_str(), (dir / "accuracy.png").string().c_str());
    return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<EvalOptions>();
    CLI::App* cmd = app.add_subcommand("eval", "Run the paper's retrieval-accuracy experiment on a generated database");
    cmd->add_option("database", o->database, ".s2db built from the generator, with --views")->required();
    cmd->add_option("--out", o->out, "report folder")->required();
    cmd->add_option("--scenarios", o->accuracy.scenarios_per_group, "scenarios per class group")->capture_default_str();
    cmd->add_option("--seed", o->accuracy.seed, "random seed")->capture_default_str();
    cmd->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace s2d::cli
