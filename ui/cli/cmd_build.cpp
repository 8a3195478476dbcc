// s2d build SOURCE... --out FILE.s2db: the offline preprocessing into one database file (import
// and analysis: parts, pieces, symmetry, OBBs, contacts, D2, light fields and representatives;
// then the views: contours, features, vocabularies), and s2d info FILE.s2db.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <memory>
#include <sstream>

#include "database/import_gltf.h"
#include "database/import_labeled_off.h"
#include "database/light_field.h"
#include "database/store.h"
#include "engine/io/json_file.h"
#include "engine/contours/view_sphere.h"
#include "engine/image/png.h"
#include "engine/render/shaded_cpu.h"
#include "ui/cli/commands.h"
#include "ui/cli/progress.h"
#include "ui/cli/view_build.h"

namespace s2d::cli {
namespace {

struct BuildOptions {
    std::vector<std::string> sources;
    std::string out;
    std::vector<std::string> categories = {"Chair", "Table", "Airplane", "Bird", "Vase"};
    size_t limit = 0;
    std::string mapping;
    std::string overrides;
    database::ViewBuildParams views;
};

bool is_labeled_psb_folder(const std::filesystem::path& dir) {
    if (!std::filesystem::is_directory(dir)) return false;
    for (const auto& category : std::filesystem::directory_iterator(dir)) {
        if (!category.is_directory()) continue;
        for (const auto& f : std::filesystem::directory_iterator(category.path()))
            if (f.path().filename().string().ends_with("_labels.txt")) return true;
    }
    return false;
}

bool has_gltf(const std::filesystem::path& dir) {
    for (const auto& f : std::filesystem::directory_iterator(dir))
        if (f.path().extension() == ".glb" || f.path().extension() == ".gltf") return true;
    return false;
}

int run_build(const BuildOptions& o) {
    database::ImportOptions options;
    if (!o.mapping.empty()) options.mapping = database::read_label_mapping(o.mapping);
    if (!o.overrides.empty()) options.overrides = database::read_orientation_overrides(o.overrides);
    database::Database db;
    database::ImportReport report;
    auto t0 = std::chrono::steady_clock::now();
    nlohmann::json sources = nlohmann::json::array();
    for (const std::string& source : o.sources) {
        if (!std::filesystem::exists(source)) throw std::runtime_error(source + ": no such file or folder");
        std::vector<database::Model> models;
        std::string kind;
        if (is_labeled_psb_folder(source)) {
            kind = "labeled-psb";
            models = database::import_labeled_psb(source, o.categories, options, o.limit, &report);
        } else if (std::filesystem::is_directory(source) && has_gltf(source)) {
            kind = "gltf-folder";
            models = database::import_gltf_folder(source, options, &report);
            // A generated collection says which style each model has: keep it for evaluation.
            std::filesystem::path manifest = std::filesystem::path(source) / "collection.json";
            if (std::filesystem::exists(manifest)) {
                nlohmann::json c = io::read_json_file(manifest);
                if (!db.meta.contains("styles")) db.meta["styles"] = nlohmann::json::object();
                for (const auto& entry : c.value("models", nlohmann::json::array()))
                    db.meta["styles"][std::filesystem::path(entry.value("file", "")).stem().string()] = entry.value("style", nlohmann::json::object());
            }
        } else {
            throw std::runtime_error(source + ": not a source s2d can build from (supported: Labeled PSB folders, "
                                              "<Category>/<id>.off with <id>_labels.txt; folders of labelled glTF models "
                                              "such as s2d generate writes)");
        }
        std::printf("%s: %zu models\n", source.c_str(), models.size());
        sources.push_back({{"path", source}, {"kind", kind}, {"models", models.size()}});
        for (auto& m : models) db.models.push_back(std::move(m));
    }
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    for (const std::string& w : report.warnings) std::fprintf(stderr, "s2d: warning: %s\n", w.c_str());
    if (db.models.empty()) throw std::runtime_error("no models found in the sources");
    db.meta["format"] = "s2d-database";
    db.meta["created_by"] = std::string("s2d ") + S2D_VERSION;
    db.meta["sources"] = sources;
    db.meta["analysis"] = {{"model_samples", options.analysis.model_samples},
                           {"part_samples", options.analysis.part_samples},
                           {"symmetry_threshold", options.analysis.symmetry_threshold},
                           {"contact_distance", options.analysis.contact_distance}};
    db.meta["stages"] = {{"import_and_analysis_seconds", seconds}};
    auto t_lfd = std::chrono::steady_clock::now();
    db.meta["representatives"] = database::representatives_json(db.models);
    db.meta["stages"]["light_fields_seconds"] = std::chrono::duration<double>(std::chrono::steady_clock::now() - t_lfd).count();
    if (o.views.views > 0) build_views_with_progress(db, o.views, o.out);
    database::write_database(o.out, db);
    if (o.views.views > 0) finish_view_build(o.out);
    std::printf("import and analysis %.1f s; wrote %s\n", seconds, o.out.c_str());
    return 0;
}

}  // namespace

void add_build_commands(CLI::App& app, Action& action) {
    auto o = std::make_shared<BuildOptions>();
    CLI::App* build = app.add_subcommand("build", "Build a part database (.s2db) from labelled model collections");
    build->add_option("sources", o->sources, "Labeled PSB folders, or folders of labelled glTF models")->required();
    build->add_option("--out", o->out, "database file to write (atomically)")->required();
    build->add_option("--categories", o->categories, "categories to import")->delimiter(',')->capture_default_str();
    build->add_option("--limit", o->limit, "at most this many models per category (0: all)");
    build->add_option("--mapping", o->mapping, "label mapping file (JSON), instead of the Labeled PSB's");
    build->add_option("--overrides", o->overrides, "orientation overrides (JSON)");
    build->add_option("--views", o->views.views, "view-sphere directions per part (0: models only)")->capture_default_str();
    build->add_option("--size", o->views.normalize.size, "drawing size in pixels")->capture_default_str();
    build->add_option("--vocab", o->views.vocabulary_words, "words per vocabulary")->capture_default_str();
    build->add_option("--vocab-samples", o->views.vocabulary_samples, "features sampled to train a vocabulary")->capture_default_str();
    build->add_option("--kmeans-iterations", o->views.kmeans_iterations, "Lloyd iterations")->capture_default_str();
    build->callback([o, &action] { action = [o] { return run_build(*o); }; });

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
