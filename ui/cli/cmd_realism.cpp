// s2d realism REAL... --out DIR [--against default|FOLDER]: how much a collection's models look
// like real ones (engine/evaluation/realism.h). Every source comes in through the importers a
// build uses; the default collection through the generator. Writes report.md, realism.json and
// pairs.png (each real model beside its nearest candidate).
#include <chrono>
#include <cmath>
#include <cstdio>
#include <filesystem>

#include "database/generator.h"
#include "database/orientation.h"
#include "database/sources.h"
#include "engine/contours/view_sphere.h"
#include "engine/evaluation/realism.h"
#include "engine/image/png.h"
#include "engine/image/text.h"
#include "engine/io/atomic_file.h"
#include "engine/render/shaded_cpu.h"
#include "ui/cli/build_options.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct RealismOptions {
    SourceOptions real;
    std::string against = "default";
    database::GeneratorParams generator;
    size_t samples = 2048;
    std::string out;
};

std::vector<database::Model> import_all(const std::vector<database::SourceRequest>& sources,
                                        const std::string& overrides_path) {
    database::OrientationOverrides overrides;
    if (!overrides_path.empty()) overrides = database::read_orientation_overrides(overrides_path);
    database::AnalysisParams analysis;
    std::vector<database::Model> models;
    for (const database::SourceRequest& s : sources) {
        database::ImportedSource imported = database::import_source(s, overrides, analysis);
        for (database::Model& m : imported.models) models.push_back(std::move(m));
    }
    return models;
}

image::Image8 model_picture(const database::Model& m, int turns, int size) {
    // Candidates are shown turned as they were matched.
    contours::ViewFrame view =
        contours::view_frame(contours::direction_from_angles(35.0f - 90.0f * float(turns), 20.0f));
    std::vector<render::ColoredMesh> parts;
    for (const database::Part& p : m.parts) parts.push_back({&p.mesh, render::label_color(p.label)});
    return render::render_shaded(parts, view, size);
}

int run_realism(const RealismOptions& o) {
    auto t0 = std::chrono::steady_clock::now();
    std::filesystem::path dir(o.out);
    prepare_output_dir(dir);
    database::BuildRequest request = build_request(o.real, {});
    std::vector<database::Model> real = import_all(request.sources, o.real.overrides);
    std::vector<database::SourceRequest> against(1);
    if (o.against == "default")
        against[0].generator = o.generator;
    else
        against[0].path = o.against;
    std::vector<database::Model> candidates = import_all(against, "");
    if (real.empty()) throw std::runtime_error("no real models imported");
    if (candidates.empty()) throw std::runtime_error(o.against + ": no models imported");

    std::vector<evaluation::RealismShape> rs, cs;
    for (size_t i = 0; i < real.size(); ++i) rs.push_back(evaluation::realism_shape(real[i], o.samples, 7 + i));
    for (size_t i = 0; i < candidates.size(); ++i)
        cs.push_back(evaluation::realism_shape(candidates[i], o.samples, 100003 + i));
    evaluation::RealismResult r = evaluation::measure_realism(rs, cs);

    // The table: Chamfer distances x 1000 (models of unit diagonal).
    std::string table =
        "| class | real | candidates | median ratio (to nearest candidate / to nearest other real) | MMD candidates | "
        "MMD real | COV candidates | COV real |\n|---|---|---|---|---|---|---|---|\n";
    nlohmann::json js = {{"against", o.against},
                         {"samples", o.samples},
                         {"classes", nlohmann::json::array()},
                         {"matches", nlohmann::json::array()}};
    for (const evaluation::RealismClass& c : r.classes) {
        char row[256];
        std::snprintf(row, sizeof row, "| %s | %zu | %zu | %.2f | %.2f | %.2f | %.0f%% | %.0f%% |\n",
                      database::class_name(c.object_class), c.real, c.candidates, c.median_ratio,
                      1000.0 * c.mmd_candidates, 1000.0 * c.mmd_real, 100.0 * c.cov_candidates, 100.0 * c.cov_real);
        table += row;
        js["classes"].push_back({{"class", database::class_name(c.object_class)},
                                 {"real", c.real},
                                 {"candidates", c.candidates},
                                 {"median_ratio", c.median_ratio},
                                 {"mmd_candidates", c.mmd_candidates},
                                 {"mmd_real", c.mmd_real},
                                 {"cov_candidates", c.cov_candidates},
                                 {"cov_real", c.cov_real}});
    }
    for (const evaluation::RealismMatch& m : r.matches)
        js["matches"].push_back({{"real", real[m.real].name},
                                 {"nearest_candidate", candidates[m.nearest_candidate].name},
                                 {"quarter_turns", m.quarter_turns},
                                 {"to_candidate", m.to_candidate},
                                 {"nearest_real", real[m.nearest_real].name},
                                 {"to_real", m.to_real}});
    std::printf("%s", table.c_str());

    // Each real model (left) beside its nearest candidate (right), eight pairs a row.
    std::vector<image::Image8> tiles;
    const uint8_t ink[3] = {60, 60, 70};
    for (const evaluation::RealismMatch& m : r.matches) {
        image::Image8 a = model_picture(real[m.real], 0, 120),
                      b = model_picture(candidates[m.nearest_candidate], m.quarter_turns, 120);
        image::Image8 pair(244, 132, 3, 255);
        for (int y = 0; y < 120; ++y)
            for (int x = 0; x < 120; ++x)
                for (int ch = 0; ch < 3; ++ch) {
                    pair.at(x, y)[ch] = a.at(x, y)[ch];
                    pair.at(124 + x, y)[ch] = b.at(x, y)[ch];
                }
        char caption[64];
        std::snprintf(caption, sizeof caption, "%.1f / %.1f", 1000.0 * m.to_candidate, 1000.0 * m.to_real);
        image::draw_text(pair, (244 - image::text_width(caption, 1)) / 2, 121, caption, 1, ink);
        tiles.push_back(std::move(pair));
    }
    image::write_png(dir / "pairs.png", image::tile_row_major(tiles, 8, 4));
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::string report = "# Realism of `" + o.against + "` against real models\n\n" + std::to_string(real.size()) +
                         " real models, " + std::to_string(candidates.size()) + " candidates, " +
                         std::to_string(o.samples) +
                         " surface samples each; Chamfer distances x 1000 on models of unit diagonal, candidates "
                         "turned about the up axis by "
                         "quarter turns.\n\n" +
                         table + "\n![pairs](pairs.png)\n";
    io::write_file_atomically(dir / "report.md", report);
    io::write_file_atomically(dir / "realism.json", js.dump(1));
    std::printf("realism of %zu real models against %zu candidates in %.1f s: %s\n", real.size(), candidates.size(), s,
                dir.string().c_str());
    return 0;
}

}  // namespace

void add_realism_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<RealismOptions>();
    CLI::App* cmd = app.add_subcommand(
        "realism", "Measure how much a collection's models look like real ones (Chamfer distance, MMD, COV)");
    add_source_options(cmd, o->real);
    cmd->add_option("--against", o->against, "the collection to measure: default (the generator) or a folder of models")
        ->capture_default_str();
    cmd->add_option("--seed", o->generator.seed, "the generator's seed, with --against default")->capture_default_str();
    cmd->add_option("--count", o->generator.count, "the generator's model count, with --against default")
        ->capture_default_str();
    cmd->add_option("--samples", o->samples, "surface samples per model")
        ->capture_default_str()
        ->check(CLI::Range(64, 100000));
    cmd->add_option("--out", o->out, "report folder")->required();
    cmd->callback([o, &action] { action = [o] { return run_realism(*o); }; });
}

}  // namespace s2d::cli
