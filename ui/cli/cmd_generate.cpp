// s2d generate --out DIR --seed S --count N: the embedded default collection as glTF files,
// one labelled node per part piece, plus collection.json (every model's style), a contact sheet
// of all models with their parts coloured by label, and one sheet per class with each model's
// family under it.
#include <chrono>
#include <cstdio>
#include <filesystem>
#include <map>

#include "database/generator.h"
#include "engine/contours/view_sphere.h"
#include "engine/image/png.h"
#include "engine/image/text.h"
#include "engine/render/shaded_cpu.h"
#include "engine/io/atomic_file.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct GenerateOptions {
    std::string out;
    database::GeneratorParams params;
    bool sheet = true;
};

int run_generate(const GenerateOptions& o) {
    if (o.params.count < 6) throw std::invalid_argument("--count must be at least 6 (one model per class)");
    if (o.params.coherence < 0.0 || o.params.coherence > 1.0)
        throw std::invalid_argument("--coherence must be within 0..1");
    std::filesystem::path dir(o.out);
    prepare_output_dir(dir);
    auto t0 = std::chrono::steady_clock::now();
    std::vector<database::GeneratedModel> models = database::generate_collection(o.params);
    nlohmann::json manifest = {{"format", "s2d-collection"},
                               {"version", 1},
                               {"seed", o.params.seed},
                               {"coherence", o.params.coherence},
                               {"models", nlohmann::json::array()}};
    // Three-quarter view from the front right, a little above: every class reads from it.
    contours::ViewFrame view = contours::view_frame(contours::direction_from_angles(35.0f, 20.0f));
    std::vector<image::Image8> tiles;
    std::map<database::ObjectClass, std::vector<image::Image8>> class_tiles;
    for (const database::GeneratedModel& g : models) {
        std::string file = g.name.substr(g.name.find('/') + 1) + ".glb";
        nlohmann::json extras = {
            {"s2d_class", database::class_name(g.object_class)}, {"s2d_frame", "y-up z-front"}, {"style", g.style}};
        geometry::write_gltf(dir / file, g.pieces, extras);
        manifest["models"].push_back(
            {{"file", file}, {"name", g.name}, {"class", database::class_name(g.object_class)}, {"style", g.style}});
        if (!o.sheet) continue;
        std::vector<render::ColoredMesh> parts;
        for (const auto& p : g.pieces) parts.push_back({&p.mesh, render::label_color(database::label_of_node(p.name))});
        tiles.push_back(render::render_shaded(parts, view, 128));
        image::Image8 big = render::render_shaded(parts, view, 200);
        const uint8_t ink[3] = {60, 60, 70};
        std::string caption = g.style.value("family", std::string());
        image::draw_text(big, (200 - image::text_width(caption, 2)) / 2, 182, caption, 2, ink);
        class_tiles[g.object_class].push_back(std::move(big));
    }
    io::write_file_atomically(dir / "collection.json", manifest.dump(1));
    if (o.sheet) {
        int columns = int(std::ceil(std::sqrt(double(tiles.size()) * 1.5)));
        image::write_png(dir / "contact_sheet.png", image::tile_row_major(tiles, columns, 2));
        for (auto& [c, pictures] : class_tiles)
            image::write_png(dir / (std::string("sheet-") + database::class_name(c) + ".png"),
                             image::tile_row_major(pictures, std::min<int>(10, int(pictures.size())), 2));
    }
    double s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("generated %zu models (", models.size());
    for (auto [c, n] : database::class_shares(o.params.count)) std::printf(" %s %d", database::class_name(c), n);
    std::printf(" ) in %.1f s into %s\n", s, dir.string().c_str());
    return 0;
}

}  // namespace

void add_generate_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<GenerateOptions>();
    CLI::App* cmd = app.add_subcommand("generate", "Write the procedural default collection as labelled glTF models");
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--seed", o->params.seed, "random seed")->capture_default_str();
    cmd->add_option("--count", o->params.count, "number of models in all")->capture_default_str();
    cmd->add_option("--coherence", o->params.coherence, "probability a part follows its model's style")
        ->capture_default_str();
    cmd->add_flag("!--no-sheet", o->sheet, "skip the contact sheet");
    cmd->callback([o, &action] { action = [o] { return run_generate(*o); }; });
}

}  // namespace s2d::cli
