// s2d build SOURCE... --out FILE.s2db: the offline preprocessing into one database file
// (database/build.h does the work: import and analysis of every source, representatives, the
// views' drawings, features and vocabularies); and s2d info FILE.s2db.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <optional>

#include "database/build.h"
#include "engine/contours/view_sphere.h"
#include "engine/image/png.h"
#include "engine/render/shaded_cpu.h"
#include "ui/cli/build_options.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/progress.h"

namespace s2d::cli {
namespace {

struct BuildOptions {
    SourceOptions sources;
    ViewOptions views;
    std::string out;
    std::string vocabularies;  // a vocabulary set (s2d vocabularies), instead of training
    std::string shard;         // "K/N"
};

int run_build(const BuildOptions& o, const GlobalOptions& global) {
    const gpu::Backend backend = gpu::parse_backend(o.views.backend);
    database::BuildRequest request = build_request(o.sources, o.views);
    if (!o.shard.empty()) request.selection = parse_shard(o.shard);
    std::optional<database::VocabularySet> vocabularies;
    if (!o.vocabularies.empty()) {
        vocabularies = database::read_vocabulary_set(o.vocabularies);
        // The set's drawing parameters are the build's. Drawing options left at their defaults
        // take the set's; options set to anything else must be the set's.
        if (!(request.views == vocabularies->trained.params)) {
            if (!(request.views == database::ViewBuildParams{}))
                throw std::invalid_argument("the drawing options (--views, --size, --vocab, ...) differ from those " +
                                            o.vocabularies + " was trained with (--views " +
                                            std::to_string(vocabularies->trained.params.views) +
                                            "); leave them out to use the set's");
            request.views = vocabularies->trained.params;
        }
        request.vocabularies = &*vocabularies;
    }
    std::unique_ptr<gpu::Context> device = request.views.views > 0 ? build_device(backend, global) : nullptr;
    request.backends = {backend, device.get()};
    request.out = o.out;
    database::BuildReport report;
    StageProgress progress;
    database::Database db = database::build(request, std::ref(progress), &report);
    progress.finish();
    for (const std::string& w : report.warnings) std::fprintf(stderr, "s2d: warning: %s\n", w.c_str());
    for (const database::SourceRecord& s : report.sources)
        std::printf("%s: %zu models (%s)\n", s.path.c_str(), s.models, s.kind.c_str());
    if (!report.resumed_from.empty())
        std::printf("resumed: %zu parts and %d vocabularies from %s\n", report.views.parts_reused,
                    index::kTermCount - report.views.vocabularies_trained, report.resumed_from.string().c_str());
    if (!report.views.backends.empty()) std::printf("feature stages: %s\n", report.views.backends.c_str());
    if (db.meta.shard)
        std::printf("shard %u of %u: %zu models\n", db.meta.shard->index, db.meta.shard->count, db.models.size());
    const auto& stages = db.meta.stage_seconds;
    if (stages.count("views")) std::printf("views, features and vocabularies %.1f s\n", stages.at("views"));
    std::printf("import and analysis %.1f s; wrote %s\n", stages.at("import_and_analysis"), o.out.c_str());
    return 0;
}

}  // namespace

void add_build_commands(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<BuildOptions>();
    CLI::App* build = app.add_subcommand("build", "Build a part database (.s2db) from labelled model collections");
    add_source_options(build, o->sources);
    build->add_option("--out", o->out, "database file to write (atomically)")->required();
    add_view_options(build, o->views);
    build->add_option(
        "--vocabularies", o->vocabularies,
        "describe with this vocabulary set (s2d vocabularies) instead of training; its drawing parameters are used");
    build->add_option("--shard", o->shard,
                      "build shard K of N (every N-th model of every source from the K-th; s2d merge joins them)");
    build->callback([o, &global, &action] { action = [o, &global] { return run_build(*o, global); }; });

    auto path = std::make_shared<std::string>();
    auto sheet = std::make_shared<std::string>();
    CLI::App* info = app.add_subcommand("info", "Describe a part database");
    info->add_option("database", *path, ".s2db file")->required();
    info->add_option("--sheet", *sheet, "also write a contact sheet of every model, parts coloured by label (PNG)");
    info->callback([path, sheet, &action] {
        action = [path, sheet] {
            auto t0 = std::chrono::steady_clock::now();
            database::Database db = database::read_database(*path);
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::printf("%s  loaded in %.0f ms\n\n", database::describe(db, *path).c_str(), ms);
            if (!sheet->empty()) {
                contours::ViewFrame view = contours::view_frame(contours::direction_from_angles(35.0f, 25.0f));
                std::vector<image::Image8> tiles;
                for (const database::Model& m : db.models) {
                    std::vector<render::ColoredMesh> parts;
                    for (const database::Part& p : m.parts) parts.push_back({&p.mesh, render::label_color(p.label)});
                    tiles.push_back(render::render_shaded(parts, view, 128));
                }
                int columns = int(std::ceil(std::sqrt(double(tiles.size()) * 1.5)));
                image::write_png(*sheet, image::tile_row_major(tiles, columns, 2));
                std::printf("wrote %s\n", sheet->c_str());
            }
            return 0;
        };
    });
}

}  // namespace s2d::cli
