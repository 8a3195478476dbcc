// s2d eval DB --out DIR: the paper's experiments (docs/evaluation.md): retrieval accuracy (on a
// generated collection, whose styles give the consistent lists), average clicks per design and
// response times (on any database), written as report.md and accuracy.png; with --recall, part
// recall against sketch noise (recall.png), alone with --recall-only.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include <omp.h>

#include "engine/database/store.h"
#include "engine/evaluation/accuracy.h"
#include "engine/evaluation/early_database.h"
#include "engine/evaluation/noise_sweep.h"
#include "engine/evaluation/part_recall.h"
#include "engine/evaluation/real_sketches.h"
#include "engine/evaluation/rebuild.h"
#include "engine/evaluation/sketch_gallery.h"
#include "engine/image/png.h"
#include "engine/io/atomic_file.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct EvalOptions {
    std::string database;
    std::string out;
    evaluation::AccuracyParams accuracy;
    evaluation::RebuildParams rebuild;
    std::vector<float> noise_sweep;  // noise levels to repeat the clicks experiment at
    std::string sketches;            // a folder of real sketches, by class
    std::string sketch_view;         // AZIMUTH,ELEVATION, or empty: searched
    bool early = false;              // also the accuracy on each class group's early database
    bool recall = false;             // also part recall against noise
    bool recall_only = false;        // part recall and nothing else
    evaluation::RecallParams recall_params;
};

// Part recall against sketch noise: its section of the report, and recall.png.
std::string recall_section(const retrieval::RetrievalIndex& ix, const evaluation::RecallParams& p,
                           const std::filesystem::path& dir) {
    const auto t0 = std::chrono::steady_clock::now();
    evaluation::RecallResult r = evaluation::evaluate_recall(ix, p);
    const std::string table = evaluation::recall_markdown(r, p);
    evaluation::write_recall_plot((dir / "recall.png").string(), r, p);
    // What the matcher compared, at the level nearest a quick sketch (noise 1).
    size_t level = 0;
    for (size_t l = 0; l < r.levels.size(); ++l)
        if (std::abs(r.levels[l].level - 1.0f) < std::abs(r.levels[level].level - 1.0f)) level = l;
    if (!r.levels.empty())
        image::write_png(dir / "recall-sketches.png", evaluation::recall_gallery(ix, r, p, level, 2));
    std::printf("part recall:\n%s\n", table.c_str());
    int no_line = 0;
    for (const evaluation::RecallLevel& l : r.levels) no_line += l.no_line;
    char took[200];
    std::snprintf(
        took, sizeof took,
        "(%d sketches showed no line and were left out; %d parts had no other model of their class; %.0f s.)\n\n",
        no_line, r.without_context_model, std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    char setup[480];
    std::snprintf(
        setup, sizeof setup,
        "Up to %d parts per class, each sketched on %d canvases %s between %.0f and %.0f degrees of elevation at every "
        "noise level; the sketch term the best of the %d nearest views; the rank of the sketched part itself among the "
        "candidates of its label, without context and with the other parts of the most alike model placed (lambda "
        "%.1f, "
        "%.1f; that model held out):\n\n",
        p.parts_per_class, p.views_per_part, p.canvas_at_views ? "at the precomputed views" : "looking from anywhere",
        double(p.min_elevation_deg), double(p.max_elevation_deg), p.nearby_views, p.lambda1, p.lambda2);
    return "## Part recall\n\n" + std::string(setup) + table +
           "\n(95% bootstrap intervals; * where the gain's excludes zero.)\n\n" +
           "![recall against noise](recall.png)\n\n![what the sketch term compares](recall-sketches.png)\n\n(Two "
           "sketches of each class near noise 1: the sketch, its part's drawing from the query view, the first "
           "candidate's.)\n\n" +
           took;
}

int run(const EvalOptions& o) {
    // Options checked before any experiment runs.
    evaluation::RealSketchParams rp;
    if (!o.sketch_view.empty()) {
        float az = 0, el = 0;
        char rest = 0;
        if (std::sscanf(o.sketch_view.c_str(), "%f,%f%c", &az, &el, &rest) != 2 || el < -90.0f || el > 90.0f)
            throw std::invalid_argument("--sketch-view '" + o.sketch_view +
                                        "': expected AZIMUTH,ELEVATION in degrees (elevation within -90..90)");
        rp.view = glm::vec2(az, el);
    }
    rp.cache_dir = whole_object_cache_directory();

    database::Database db = database::read_database(o.database);
    if (!db.views) throw std::runtime_error(o.database + ": has no views (build it with --views N)");
    std::filesystem::path dir(o.out);
    prepare_output_dir(dir);
    retrieval::RetrievalIndex ix(db);
    const bool within = o.rebuild.scoring.detail == retrieval::DetailTerm::WithinCategory;
    const std::string scoring =
        std::string("Context terms: detail ") + (within ? "within one category" : "as written") +
        (o.rebuild.scoring.neutral_empty_context ? ", empty Omega neutral" : ", empty Omega 0") +
        "; sketch term: the best of the " + std::to_string(o.rebuild.nearby_views) + " nearest views.\n\n";
    std::string report = "# s2d evaluation\n\nDatabase: `" + o.database + "` (" + std::to_string(db.models.size()) +
                         " models, " + std::to_string(db.views->params.views) + " views, " +
                         std::to_string(db.views->vocabularies[0].size()) + " words).\n\n" + scoring;
    if (o.recall_only) {
        report += recall_section(ix, o.recall_params, dir);
        io::write_file_atomically(dir / "report.md", report);
        std::printf("wrote %s\n", (dir / "report.md").string().c_str());
        return 0;
    }
    auto t0 = std::chrono::steady_clock::now();
    {
        evaluation::AccuracyResult r = evaluation::evaluate_accuracy(ix, o.accuracy);
        std::string table = evaluation::accuracy_markdown(r, o.accuracy);
        std::string source = db.meta.has_styles()
                                 ? "the generator's styles"
                                 : "geometry alone (D2 and box proportions of the placed labels' parts)";
        report +=
            "## Retrieval accuracy\n\nShare of scenarios with 3 or more of the top 10 in the consistent list, made "
            "from " +
            source + " (docs/evaluation.md), per lambda1, lambda2:\n\n" + table + "\n![accuracy](accuracy.png)\n\n";
        evaluation::write_accuracy_plot((dir / "accuracy.png").string(), r, o.accuracy);
        std::printf("consistent lists from %s\n%s\n", source.c_str(), table.c_str());
    }
    if (o.early) {
        evaluation::EarlyDatabaseResult early = evaluation::evaluate_early_databases(ix, o.accuracy);
        std::string table = evaluation::early_databases_markdown(early, o.accuracy);
        report +=
            "## While the database builds\n\nThe same scenarios on each class group's early database (what a first run "
            "hands over when that group is the first to finish: the finished file's models and words for that group "
            "alone, so TF-IDF weights counted over its drawings only) / on the finished file:\n\n" +
            table + "\n";
        std::printf("early database / finished file:\n%s\n", table.c_str());
    }
    double accuracy_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    image::write_png(dir / "sketches.png",
                     evaluation::sketch_gallery(db, o.rebuild.sketch, {0.0f, 0.5f, 1.0f, 2.0f}, o.rebuild.azimuth,
                                                o.rebuild.elevation, o.rebuild.seed));
    t0 = std::chrono::steady_clock::now();
    evaluation::RebuildResult rebuild = evaluation::evaluate_rebuilds(ix, o.rebuild);
    double rebuild_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string clicks = evaluation::clicks_markdown(rebuild, o.rebuild),
                timing = evaluation::timing_markdown(rebuild, db);
    char acceptance[240];
    std::snprintf(
        acceptance, sizeof acceptance,
        "Acceptance: %s, D2 within %.3f%s; it accepts %.0f%% of the same-label part pairs of different models.\n\n",
        db.meta.has_styles() && o.rebuild.match_style ? "the target's recorded style" : "geometry alone",
        double(rebuild.d2_tolerance), rebuild.calibrated ? " (calibrated on this collection)" : "",
        100.0 * rebuild.pass_fraction);
    clicks = acceptance + clicks;
    char sketch_line[200];
    std::snprintf(sketch_line, sizeof sketch_line,
                  "sketches at noise level %.2f (0: exact traces), %d per design, the same under every lambda",
                  double(o.rebuild.sketch.level), std::max(1, o.rebuild.trials));
    report +=
        "## Average clicks per design\n\nA simulated user rebuilds held-out models part by part and selects candidates "
        "until one is close enough to the target's part (docs/evaluation.md); " +
        std::string(sketch_line) +
        (o.rebuild.take_suggestions ? "; the user looks at the suggestions of a part's label before sketching it"
                                    : "; suggestions not taken") +
        ". Excess clicks are clicks beyond one a part; suggested parts were taken from the suggestions; capped parts "
        "are those where none of the first " +
        std::to_string(o.rebuild.browse) +
        " candidates passed; the interval is a bootstrap over the paired designs:\n\n" + clicks +
        "\n![sketches](sketches.png)\n\n(Each class's largest part: its drawing, then the simulated sketch at noise 0, "
        "0.5, 1 and 2.)\n" +
        "\n## Response time\n\nPer part, over the rebuilds with the last lambdas; retrieval is the last stroke's "
        "sketch encoding and Eq. 1, assembly is fit, placement, snapping and stitching:\n\n" +
        timing + "\n";
    if (!o.noise_sweep.empty()) {
        t0 = std::chrono::steady_clock::now();
        evaluation::NoiseSweep sweep = evaluation::sweep_noise(ix, o.rebuild, o.noise_sweep);
        std::string table = evaluation::noise_sweep_markdown(sweep, o.rebuild);
        evaluation::write_noise_sweep_plot((dir / "noise-sweep.png").string(), sweep, o.rebuild);
        char took[96];
        std::snprintf(took, sizeof took, "(%.0f s.)\n\n",
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        report +=
            "## Clicks against sketch noise\n\nThe clicks experiment repeated at each noise level, the same designs "
            "and "
            "paired sketches; the difference is the last lambdas' excess clicks minus the first's:\n\n" +
            table + "\n![noise sweep](noise-sweep.png)\n\n" + took;
        std::printf("%s", table.c_str());
    }
    if (!o.sketches.empty()) {
        t0 = std::chrono::steady_clock::now();
        evaluation::RealSketchResult real = evaluation::evaluate_real_sketches(ix, o.sketches, rp);
        for (const std::string& problem : real.cache_problems)
            std::fprintf(stderr, "s2d: warning: %s\n", problem.c_str());
        std::string table = evaluation::real_sketches_markdown(real, rp);
        char took[96];
        std::snprintf(took, sizeof took, "(%.0f s.)\n\n",
                      std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
        report += "## Real sketches of whole objects\n\n`" + o.sketches +
                  "`, each sketch ranking its class group's models by the "
                  "whole-object sketch term from " +
                  (rp.view ? "the view " + o.sketch_view : std::string("the best of 25 coarse views")) + ":\n\n" +
                  table + "\n" + took;
        std::printf("%s", table.c_str());
    }
    if (o.recall) report += recall_section(ix, o.recall_params, dir);
    char tail[160];
    std::snprintf(tail, sizeof tail, "Computed in %.0f s (accuracy) and %.0f s (rebuilds), on %d threads.\n",
                  accuracy_s, rebuild_s, omp_get_max_threads());
    report += tail;
    io::write_file_atomically(dir / "report.md", report);
    std::printf("%s\n%s", clicks.c_str(), timing.c_str());
    std::printf("wrote %s\n", (dir / "report.md").string().c_str());
    return 0;
}

}  // namespace

void add_eval_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<EvalOptions>();
    CLI::App* cmd = app.add_subcommand(
        "eval", "Run the paper's experiments: retrieval accuracy, clicks per design, response times");
    cmd->add_option("database", o->database, ".s2db built with --views")->required();
    cmd->add_option("--out", o->out, "report folder")->required();
    cmd->add_option("--scenarios", o->accuracy.scenarios_per_group, "scenarios per class group")->capture_default_str();
    cmd->add_option_function<uint64_t>(
        "--seed", [o](uint64_t seed) { o->accuracy.seed = o->recall_params.seed = seed; }, "random seed (default 1)");
    cmd->add_option("--designs", o->rebuild.designs_per_class,
                    "held-out models rebuilt per class (clicks, response times); 0: all")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--trials", o->rebuild.trials, "sketches of each held-out model, each rebuilt under every lambda")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option("--noise", o->rebuild.sketch.level,
                    "how rough the simulated sketches are: 0 exact traces, 1 a quick human sketch")
        ->capture_default_str()
        ->check(CLI::Range(0.0f, 4.0f));
    cmd->add_option_function<std::string>(
           "--detail-term",
           [o](const std::string& v) {
               o->rebuild.scoring.detail =
                   v == "within-category" ? retrieval::DetailTerm::WithinCategory : retrieval::DetailTerm::AsWritten;
               o->accuracy.scoring.detail = o->rebuild.scoring.detail;
           },
           "Eq. 1's detail term: as-written (placed part against the candidate) or within-category (against the "
           "candidate "
           "model's part of the placed label)")
        ->check(CLI::IsMember({"as-written", "within-category"}));
    cmd->add_flag_function(
        "--neutral-empty-context",
        [o](int64_t) { o->rebuild.scoring.neutral_empty_context = o->accuracy.scoring.neutral_empty_context = true; },
        "candidates with no placed neighbour get the mean context terms instead of 0");
    cmd->add_option("--sketches", o->sketches,
                    "a folder of real whole-object sketches in folders named by class (stroke .json, SVG .svg or .png)")
        ->check(CLI::ExistingDirectory);
    cmd->add_option("--sketch-view", o->sketch_view,
                    "AZIMUTH,ELEVATION the real sketches were drawn from (default: the best of 25 views)");
    cmd->add_flag("!--no-suggestions", o->rebuild.take_suggestions,
                  "the simulated user never takes a suggestion, it sketches every part");
    cmd->add_flag("--early", o->early,
                  "also the accuracy on each class group's database while a first run builds it (its words alone)");
    cmd->add_option("--noise-sweep", o->noise_sweep,
                    "repeat the clicks experiment at these noise levels (e.g. 0,0.5,1,2) and plot it")
        ->delimiter(',')
        ->check(CLI::Range(0.0f, 4.0f));
    cmd->add_flag(
        "--recall", o->recall,
        "also part recall: each sampled part sketched at several noise levels, its own rank without and with context");
    cmd->add_flag("--recall-only", o->recall_only, "part recall and no other experiment");
    cmd->add_option("--recall-parts", o->recall_params.parts_per_class,
                    "parts sketched per class for part recall (0: every part)")
        ->capture_default_str()
        ->check(CLI::NonNegativeNumber);
    cmd->add_option("--recall-views", o->recall_params.views_per_part,
                    "views each part is sketched from for part recall")
        ->capture_default_str()
        ->check(CLI::PositiveNumber);
    cmd->add_option_function<int>(
           "--nearby-views",
           [o](int k) { o->accuracy.nearby_views = o->rebuild.nearby_views = o->recall_params.nearby_views = k; },
           "the sketch term is the best match over this many precomputed views nearest the canvas (default 3; 1: the "
           "nearest alone)")
        ->check(CLI::Range(1, 16));
    cmd->add_flag("--recall-at-views", o->recall_params.canvas_at_views,
                  "part recall: canvases at the precomputed views (the lattice's spacing taken out)");
    cmd->add_option("--recall-noise", o->recall_params.levels, "noise levels for part recall")
        ->delimiter(',')
        ->check(CLI::Range(0.0f, 4.0f));
    cmd->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace s2d::cli
