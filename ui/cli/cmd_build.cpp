// s2d build SOURCE... --out FILE.s2db: the offline preprocessing into one database file
// (database/build.h does the work: import and analysis of every source, representatives, the
// views' drawings, features and vocabularies); and s2d info FILE.s2db.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "database/build.h"
#include "engine/contours/view_sphere.h"
#include "engine/image/png.h"
#include "engine/render/shaded_cpu.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/progress.h"

namespace s2d::cli {
namespace {

struct BuildOptions {
    std::vector<std::string> sources;
    std::string out;
    std::vector<std::string> categories;
    std::vector<std::string> classes;
    std::vector<std::string> mappings;
    size_t limit = 0;
    std::string overrides;
    database::ViewBuildParams views;
    std::string backend = "auto";
};

// An option given once applies to every source; given once per source, to each in order.
std::string per_source(const std::vector<std::string>& values, size_t i, size_t sources, const char* option) {
    if (values.empty()) return "";
    if (values.size() == 1) return values[0];
    if (values.size() != sources)
        throw std::invalid_argument(std::string(option) + " is given " + std::to_string(values.size()) + " times for " + std::to_string(sources) +
                                    " sources: give it once for all, or once per source");
    return values[i];
}

// The device the feature stages may use: none for --backend cpu; with auto, a machine without
// a usable Vulkan device builds on the CPU (said so); with vulkan, it is an error.
std::unique_ptr<gpu::Context> build_device(features::FeatureBackend backend, const GlobalOptions& global) {
    if (backend == features::FeatureBackend::Cpu) return nullptr;
    try {
        return std::make_unique<gpu::Context>(context_options_from_environment(global.device));
    } catch (const std::exception& e) {
        if (backend == features::FeatureBackend::Vulkan) throw;
        std::fprintf(stderr, "s2d: note: no usable Vulkan device (%s); the feature stages run on the CPU\n", e.what());
        return nullptr;
    }
}

int run_build(const BuildOptions& o, const GlobalOptions& global) {
    const features::FeatureBackend backend = features::parse_feature_backend(o.backend);
    database::BuildRequest request;
    for (size_t i = 0; i < o.sources.size(); ++i) {
        database::SourceRequest source;
        source.path = o.sources[i];
        source.categories = o.categories;
        source.limit = o.limit;
        source.mapping = per_source(o.mappings, i, o.sources.size(), "--mapping");
        if (std::string c = per_source(o.classes, i, o.sources.size(), "--class"); !c.empty()) {
            source.object_class = database::parse_class(c);
            if (!source.object_class) throw std::invalid_argument("--class '" + c + "': no such class (chair, table, airplane, bird, vase, lamp)");
        }
        request.sources.push_back(source);
    }
    request.overrides = o.overrides;
    request.views = o.views;
    std::unique_ptr<gpu::Context> device = o.views.views > 0 ? build_device(backend, global) : nullptr;
    request.backends = {backend, device.get()};
    request.created_by = std::string("s2d ") + S2D_VERSION;
    request.out = o.out;
    database::BuildReport report;
    StageProgress progress;
    database::Database db = database::build(request, std::ref(progress), &report);
    progress.finish();
    for (const std::string& w : report.warnings) std::fprintf(stderr, "s2d: warning: %s\n", w.c_str());
    for (const database::SourceRecord& s : report.sources) std::printf("%s: %zu models (%s)\n", s.path.c_str(), s.models, s.kind.c_str());
    if (!report.resumed_from.empty())
        std::printf("resumed: %zu parts and %d vocabularies from %s\n", report.views.parts_reused, index::kTermCount - report.views.vocabularies_trained,
                    report.resumed_from.string().c_str());
    if (!report.views.backends.empty()) std::printf("feature stages: %s\n", report.views.backends.c_str());
    const auto& stages = db.meta.stage_seconds;
    if (stages.count("views")) std::printf("views, features and vocabularies %.1f s\n", stages.at("views"));
    std::printf("import and analysis %.1f s; wrote %s\n", stages.at("import_and_analysis"), o.out.c_str());
    return 0;
}

}  // namespace

void add_build_commands(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<BuildOptions>();
    CLI::App* build = app.add_subcommand("build", "Build a part database (.s2db) from labelled model collections");
    build->add_option("sources", o->sources,
                      "folders: Labeled PSB, COSEG (shapes/ + gt/), OBJ files with groups, glTF files with named nodes; mixable")
        ->required();
    build->add_option("--out", o->out, "database file to write (atomically)")->required();
    build->add_option("--categories", o->categories, "Labeled PSB categories to import (default: every one present)")->delimiter(',');
    build->add_option("--class", o->classes, "class of a source whose folder name does not say it (once, or once per source)");
    build->add_option("--limit", o->limit, "at most this many models per category or class (0: all)");
    build->add_option("--mapping", o->mappings, "label mapping file (JSON), instead of the format's own (once, or once per source)");
    build->add_option("--overrides", o->overrides, "orientation overrides (JSON)");
    build->add_option("--views", o->views.views, "view-sphere directions per part (0: models only)")->capture_default_str();
    build->add_option("--size", o->views.describe.normalize.size, "matching size of the drawings in pixels")->capture_default_str();
    build->add_option("--line-width", o->views.describe.contours.line_width_px, "contour line width in pixels")->capture_default_str();
    build->add_option("--sc-threshold", o->views.describe.contours.sc_threshold, "suggestive-contour threshold (x rtsc feature size^-2)")->capture_default_str();
    build->add_option("--sc-fade", o->views.describe.contours.sc_fade, "drop weak suggestive contours as rtsc's fading does (rtsc: 0.03)")->capture_default_str();
    build->add_option("--vocab", o->views.vocabulary_words, "words per vocabulary")->capture_default_str();
    build->add_option("--vocab-samples", o->views.vocabulary_samples, "features sampled to train a vocabulary")->capture_default_str();
    build->add_option("--kmeans-iterations", o->views.kmeans_iterations, "Lloyd iterations")->capture_default_str();
    build->add_option("--backend", o->backend,
                      "where the feature stages run: auto (measure each stage both ways on the build's drawings, keep the faster), vulkan, cpu")
        ->capture_default_str();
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
