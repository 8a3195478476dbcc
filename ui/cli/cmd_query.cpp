// s2d query DB --class C --label L --sketch FILE --view AZ,EL [--placed MODEL:LABEL,...]:
// the ranked candidates of Eq. 1 with their three terms, and a gallery PNG of the best.
// With --whole instead of --label: a sketch of the whole object ranks the models.
#include <cmath>
#include <cstdio>
#include <sstream>

#include <nlohmann/json.hpp>

#include "engine/database/store.h"
#include "engine/contours/view_sphere.h"
#include "engine/image/png.h"
#include "engine/render/shaded_cpu.h"
#include "engine/retrieval/retrieval.h"
#include "engine/retrieval/sketch_encoder.h"
#include "engine/retrieval/whole_object.h"
#include "engine/retrieval/suggestions.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

struct QueryOptions {
    std::string database;
    std::string object_class;
    std::string label;
    std::string sketch;
    std::string view = "0,0";
    std::vector<std::string> placed;
    double lambda1 = 0.5, lambda2 = 0.5;
    size_t top = 10;
    bool json = false;
    std::string gallery;
    int suggest = 0;
    bool whole = false;
    bool no_cache = false;
};

retrieval::PartRef parse_placed(const database::Database& db, const std::string& spec) {
    size_t colon = spec.rfind(':');
    if (colon == std::string::npos) throw std::invalid_argument("--placed '" + spec + "': expected MODEL:LABEL");
    std::string model = spec.substr(0, colon), label = spec.substr(colon + 1);
    for (uint32_t m = 0; m < db.models.size(); ++m) {
        if (db.models[m].name != model) continue;
        for (uint32_t p = 0; p < db.models[m].parts.size(); ++p)
            if (db.models[m].parts[p].label == label) return {m, p};
        throw std::invalid_argument("--placed '" + spec + "': model " + model + " has no part labelled " + label);
    }
    throw std::invalid_argument("--placed '" + spec + "': no model named " + model);
}

// A sketch of the whole object: the class group's models ranked against their whole drawings.
int run_whole(const QueryOptions& o, const retrieval::RetrievalIndex& ix, const retrieval::SketchEncoder& encoder,
              database::ObjectClass c, const contours::ViewFrame& frame, int view) {
    index::SparseHistogram sketch = encoder.encode_normalized(encoder.describer().normalize_file(o.sketch));
    if (sketch.empty()) throw std::runtime_error(o.sketch + ": the sketch gives no visual words");
    retrieval::WholeObjectIndex whole(ix, o.no_cache ? std::filesystem::path() : whole_object_cache_directory());
    std::vector<retrieval::ModelMatch> result = whole.rank(c, sketch, view, o.top);
    for (const std::string& problem : whole.cache_problems())
        std::fprintf(stderr, "s2d: warning: %s\n", problem.c_str());
    if (whole.views_from_cache() > 0 && !o.json)
        std::fprintf(stderr, "s2d: whole-model drawings of view %d read from the cache\n", view);
    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < result.size(); ++i) {
        const database::Model& m = ix.db().models[result[i].model];
        if (o.json)
            out.push_back({{"rank", i + 1},
                           {"model", m.name},
                           {"class", database::class_name(m.object_class)},
                           {"score", result[i].score}});
        else
            std::printf("%2zu  %-28s %-9s score %.4f\n", i + 1, m.name.c_str(), database::class_name(m.object_class),
                        result[i].score);
    }
    if (o.json) std::printf("%s\n", out.dump(2).c_str());
    if (!o.gallery.empty() && !result.empty()) {
        std::vector<image::Image8> tiles;
        for (const retrieval::ModelMatch& r : result) {
            std::vector<render::ColoredMesh> parts;
            for (const database::Part& p : ix.db().models[r.model].parts)
                parts.push_back({&p.mesh, render::label_color(p.label)});
            tiles.push_back(render::render_shaded(parts, frame, 160));
        }
        image::write_png(o.gallery, image::tile_row_major(tiles, 5, 4));
        if (!o.json) std::printf("gallery: %s\n", o.gallery.c_str());
    }
    return 0;
}

int run(const QueryOptions& o) {
    database::Database db = database::read_database(o.database);
    if (!db.views)
        throw std::runtime_error(o.database + ": has no views to match sketches against (build it with --views N)");
    auto c = database::parse_class(o.object_class);
    if (!c) throw std::invalid_argument("unknown class '" + o.object_class + "'");
    float az = 0.0f, el = 0.0f;
    char comma = 0;
    std::istringstream vs(o.view);
    if (!(vs >> az >> comma >> el) || comma != ',' || !std::isfinite(az) || !std::isfinite(el) || el < -90.0f ||
        el > 90.0f)
        throw std::invalid_argument("--view '" + o.view +
                                    "': expected AZIMUTH,ELEVATION in degrees, elevation within -90..90");
    retrieval::RetrievalIndex ix(db);
    contours::ViewSphere sphere(ix.views());
    contours::ViewFrame frame = contours::view_frame(contours::direction_from_angles(az, el));

    retrieval::SketchEncoder encoder(ix);
    if (o.whole) return run_whole(o, ix, encoder, *c, frame, sphere.nearest(frame.toward_camera));
    if (o.label.empty()) throw std::invalid_argument("--label is needed (or --whole for a sketch of the whole object)");
    std::vector<retrieval::PartRef> placed;
    for (const std::string& p : o.placed) placed.push_back(parse_placed(db, p));
    retrieval::QuerySettings settings;
    settings.lambda1 = o.lambda1, settings.lambda2 = o.lambda2, settings.top = o.top;
    const retrieval::Query q = retrieval::canvas_query(
        ix, *c, o.label, encoder.encode_normalized(encoder.describer().normalize_file(o.sketch)), frame.toward_camera,
        std::move(placed), settings);
    if (q.sketch.empty()) throw std::runtime_error(o.sketch + ": the sketch gives no visual words");
    std::vector<retrieval::Candidate> result = retrieval::retrieve(ix, q);

    nlohmann::json out = nlohmann::json::array();
    for (size_t i = 0; i < result.size(); ++i) {
        const retrieval::Candidate& r = result[i];
        const database::Model& m = db.models[r.part.model];
        if (o.json) {
            out.push_back({{"rank", i + 1},
                           {"model", m.name},
                           {"label", m.parts[r.part.part].label},
                           {"score", r.score},
                           {"sketch", r.sketch_term},
                           {"detail", r.detail_term},
                           {"style", r.style_term},
                           {"context", r.context_size}});
        } else {
            std::printf(
                "%2zu  %-28s %-10s score %.4f = sketch %.4f + %.2f x detail %.4f + %.2f x style %.4f  (|Omega| %d)\n",
                i + 1, m.name.c_str(), m.parts[r.part.part].label.c_str(), r.score, r.sketch_term, q.lambda1,
                r.detail_term, q.lambda2, r.style_term, r.context_size);
        }
    }
    if (o.suggest > 0 && !result.empty()) {
        // What to add next once the best candidate is placed (paper, "Suggesting adjacent parts").
        std::vector<std::string> in_design;
        for (const retrieval::PartRef& p : q.placed) in_design.push_back(db.models[p.model].parts[p.part].label);
        retrieval::SuggestionParams sp;
        sp.count = o.suggest;
        std::vector<retrieval::PartRef> next = retrieval::suggest_adjacent_parts(ix, result, in_design, sp);
        nlohmann::json js = nlohmann::json::array();
        for (const retrieval::PartRef& p : next) {
            const database::Model& m = db.models[p.model];
            if (o.json)
                js.push_back({{"model", m.name}, {"label", m.parts[p.part].label}});
            else
                std::printf("suggested next: %-28s %s\n", m.name.c_str(), m.parts[p.part].label.c_str());
        }
        if (o.json) out = {{"candidates", out}, {"suggestions", js}};
    }
    if (o.json) std::printf("%s\n", out.dump(2).c_str());
    if (result.empty()) std::fprintf(stderr, "s2d: no candidate shares a visual word with the sketch\n");
    if (!o.gallery.empty() && !result.empty()) {
        std::vector<image::Image8> tiles;
        for (const retrieval::Candidate& r : result) {
            const database::Part& p = db.models[r.part.model].parts[r.part.part];
            tiles.push_back(render::render_shaded({{&p.mesh, render::label_color(p.label)}}, frame, 160));
        }
        image::write_png(o.gallery, image::tile_row_major(tiles, 5, 4));
        if (!o.json) std::printf("gallery: %s\n", o.gallery.c_str());
    }
    return 0;
}

}  // namespace

void add_query_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<QueryOptions>();
    CLI::App* cmd = app.add_subcommand("query", "Rank a database's parts for a sketch in context (Eq. 1)");
    cmd->add_option("database", o->database, ".s2db built with --views")->required();
    cmd->add_option("--class", o->object_class, "class of the design (chair, table, airplane, bird, vase, lamp)")
        ->required();
    cmd->add_option("--label", o->label, "the part being sketched (seat, back, ...)");
    cmd->add_flag("--whole", o->whole, "the sketch is of the whole object: rank the class group's models");
    cmd->add_flag("--no-cache", o->no_cache,
                  "with --whole: draw the whole models afresh, neither reading nor writing the cache");
    cmd->add_option("--sketch", o->sketch,
                    "the sketch: strokes (.json), SVG stroke paths (.svg) or a line drawing (.png)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--view", o->view, "the view sketched from: AZIMUTH,ELEVATION in degrees")->capture_default_str();
    cmd->add_option("--placed", o->placed, "parts already placed, MODEL:LABEL")->delimiter(',');
    cmd->add_option("--lambda1", o->lambda1, "weight of the detail term")->capture_default_str();
    cmd->add_option("--lambda2", o->lambda2, "weight of the style term")->capture_default_str();
    cmd->add_option("--top", o->top, "how many candidates")->capture_default_str();
    cmd->add_flag("--json", o->json, "print JSON");
    cmd->add_option("--gallery", o->gallery, "write the candidates, rendered from the query view, to this PNG");
    cmd->add_option("--suggest", o->suggest, "also suggest this many adjacent parts to add next");
    cmd->callback([o, &action] { action = [o] { return run(*o); }; });
}

}  // namespace s2d::cli
