// Writes the seed corpora that come from s2d's own writers (corpus/README.md lists which), so
// every seed is a well-formed file of its kind: `make_seeds CORPUS_DIR`. The hand-written seeds
// (strokes, SVG, label maps, orientation overrides, .seg files) are kept as they are.
#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <map>

#include "database/vocabulary_set.h"
#include "engine/database/store.h"
#include "engine/geometry/gltf_io.h"
#include "engine/geometry/mesh_io.h"
#include "engine/image/png.h"
#include "engine/index/vocabulary_file.h"
#include "engine/io/atomic_file.h"
#include "engine/io/section_file.h"
#include "engine/session/script.h"
#include "tests/fuzz/fuzz_database.h"
#include "tests/fuzz/fuzz_input.h"
#include "tests/support/small_views.h"

namespace fs = std::filesystem;
using namespace s2d;

namespace {

void write_text(const fs::path& path, const std::string& text) {
    fs::create_directories(path.parent_path());
    io::write_file_atomically(path, text);
}

std::string bytes_of(const fs::path& path) { return io::read_file(path); }

// A mesh's first `count` faces and the vertices they use.
geometry::Mesh first_faces(const geometry::Mesh& mesh, size_t count) {
    geometry::Mesh out = mesh;
    out.faces.resize(std::min(out.faces.size(), count));
    if (!out.face_groups.empty()) out.face_groups.resize(out.faces.size());
    std::vector<uint32_t> remap(out.positions.size(), UINT32_MAX);
    std::vector<glm::vec3> used;
    for (glm::uvec3& f : out.faces)
        for (int k = 0; k < 3; ++k) {
            if (remap[f[k]] == UINT32_MAX) remap[f[k]] = uint32_t(used.size()), used.push_back(out.positions[f[k]]);
            f[k] = remap[f[k]];
        }
    out.positions = used;
    return out;
}

// A model's two smallest parts as one mesh whose groups are the part labels, each cut to its
// first 48 faces: a real model's geometry, small enough (a few KB) that the importers' part
// analysis runs in milliseconds even instrumented, as scripts/fuzz.sh's -max_len keeps it.
geometry::Mesh whole_mesh(const database::Model& m) {
    std::vector<const database::Part*> parts;
    for (const database::Part& p : m.parts) parts.push_back(&p);
    std::sort(parts.begin(), parts.end(), [](const database::Part* a, const database::Part* b) {
        return a->mesh.faces.size() < b->mesh.faces.size();
    });
    parts.resize(std::min<size_t>(parts.size(), 2));
    geometry::Mesh all;
    for (const database::Part* p : parts) {
        geometry::Mesh part = first_faces(p->mesh, 48);
        part.group_names = {p->label};
        part.face_groups.assign(part.faces.size(), 0);
        geometry::append(all, part);
    }
    return all;
}

// A model with every part cut to its first `count` faces (its pieces to those faces): the
// database seeds' models, a few KB each instead of some 70, so that a mutated database reads in
// well under a millisecond and its buffers stay below the sizes the instrumented allocator maps
// afresh for every input.
database::Model small_model(const database::Model& m, size_t count) {
    database::Model out = m;
    for (database::Part& p : out.parts) {
        p.mesh = first_faces(p.mesh, count);
        std::vector<database::Piece> pieces;
        for (database::Piece piece : p.pieces) {
            std::erase_if(piece.faces, [&](uint32_t f) { return f >= p.mesh.faces.size(); });
            if (!piece.faces.empty()) pieces.push_back(std::move(piece));
        }
        p.pieces = std::move(pieces);
        if (p.source_faces.size() > p.mesh.faces.size()) p.source_faces.resize(p.mesh.faces.size());
    }
    return out;
}

// A PartNet shape as fuzz_partnet takes it: meta.json, result.json with one node per group
// (named as PartNet names the part, one level below the root), then each group's faces as a
// two-sided OBJ (every triangle once per winding, as PartNet writes them).
std::string partnet_shape_text(const geometry::Mesh& mesh, database::ObjectClass c, const std::string& sep) {
    const std::string cls = database::class_name(c);
    std::string category = cls;
    category[0] = char(std::toupper(static_cast<unsigned char>(category[0])));
    nlohmann::json children = nlohmann::json::array();
    std::string objs;
    for (uint32_t g = 0; g < mesh.group_names.size(); ++g) {
        const std::string obj = "original-" + std::to_string(g + 1);
        const std::string& label = mesh.group_names[g];
        const std::map<std::string, std::string> chair_names = {
            {"seat", "chair_seat"}, {"back", "chair_back"}, {"legs", "chair_base"}, {"armrest", "chair_arm"}};
        const std::string name =
            c == database::ObjectClass::Chair && chair_names.count(label) ? chair_names.at(label) : label;
        children.push_back({{"text", name}, {"name", name}, {"id", g + 1}, {"objs", {obj}}});
        std::string text;
        std::vector<uint32_t> remap(mesh.positions.size(), UINT32_MAX);
        uint32_t used = 0;
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            if (mesh.face_groups[f] != g) continue;
            uint32_t k[3];
            for (int i = 0; i < 3; ++i) {
                uint32_t& r = remap[mesh.faces[f][i]];
                if (r == UINT32_MAX) {
                    r = ++used;
                    const glm::vec3 p = mesh.positions[mesh.faces[f][i]];
                    text += "v " + std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
                }
                k[i] = r;
            }
            text += "f " + std::to_string(k[0]) + " " + std::to_string(k[1]) + " " + std::to_string(k[2]) + "\n";
            text += "f " + std::to_string(k[0]) + " " + std::to_string(k[2]) + " " + std::to_string(k[1]) + "\n";
        }
        objs += sep + text;
    }
    nlohmann::json meta = {{"model_id", "seed"}, {"anno_id", "1"}, {"version", "2"}, {"model_cat", category}};
    nlohmann::json root = {{"text", cls}, {"name", cls}, {"id", 0}, {"children", children}};
    return meta.dump() + sep + nlohmann::json::array({root}).dump() + objs;
}

std::string off_text(const geometry::Mesh& mesh) {
    std::string s = "OFF\n" + std::to_string(mesh.positions.size()) + " " + std::to_string(mesh.faces.size()) + " 0\n";
    for (const auto& p : mesh.positions)
        s += std::to_string(p.x) + " " + std::to_string(p.y) + " " + std::to_string(p.z) + "\n";
    for (const auto& f : mesh.faces)
        s += "3 " + std::to_string(f.x) + " " + std::to_string(f.y) + " " + std::to_string(f.z) + "\n";
    return s;
}

// Labeled PSB labels: a label line, then the 1-based faces of that label.
std::string psb_labels_text(const geometry::Mesh& mesh) {
    std::string s;
    for (uint32_t g = 0; g < mesh.group_names.size(); ++g) {
        s += mesh.group_names[g] + "\n";
        for (size_t f = 0; f < mesh.faces.size(); ++f)
            if (mesh.face_groups[f] == g) s += std::to_string(f + 1) + " ";
        s += "\n";
    }
    return s;
}

}  // namespace

int main(int argc, char** argv) {
    if (argc != 2) {
        std::fprintf(stderr, "usage: make_seeds CORPUS_DIR\n");
        return 2;
    }
    const fs::path out = argv[1];
    const retrieval::RetrievalIndex& index = fuzz::fuzz_index();
    const database::Database& db = index.db();
    const std::string sep(fuzz::kPartSeparator);

    // Meshes: the smallest generated model whole (OFF, OBJ, glTF, glb, OFF + labels).
    const database::Model* smallest = &db.models[0];
    for (const auto& m : db.models)
        if (whole_mesh(m).faces.size() < whole_mesh(*smallest).faces.size()) smallest = &m;
    const geometry::Mesh mesh = whole_mesh(*smallest);
    write_text(out / "fuzz_off/model.off", off_text(mesh));
    fs::create_directories(out / "fuzz_obj");
    geometry::write_obj(out / "fuzz_obj/model.obj", mesh);
    std::vector<geometry::NamedMesh> nodes;
    for (uint32_t g = 0; g < mesh.group_names.size(); ++g) {
        geometry::NamedMesh n{mesh.group_names[g], {}};
        std::vector<uint32_t> remap(mesh.positions.size(), UINT32_MAX);
        for (size_t f = 0; f < mesh.faces.size(); ++f) {
            if (mesh.face_groups[f] != g) continue;
            glm::uvec3 face;
            for (int k = 0; k < 3; ++k) {
                uint32_t& r = remap[mesh.faces[f][k]];
                if (r == UINT32_MAX)
                    r = uint32_t(n.mesh.positions.size()), n.mesh.positions.push_back(mesh.positions[mesh.faces[f][k]]);
                face[k] = r;
            }
            n.mesh.faces.push_back(face);
        }
        nodes.push_back(std::move(n));
    }
    fs::create_directories(out / "fuzz_gltf");
    fs::create_directories(out / "fuzz_glb");
    geometry::write_gltf(out / "fuzz_gltf/model.gltf", nodes,
                         {{"s2d_class", database::class_name(smallest->object_class)}});
    geometry::write_gltf(out / "fuzz_glb/model.glb", nodes,
                         {{"s2d_class", database::class_name(smallest->object_class)}});
    write_text(out / "fuzz_labeled_off/model.off+lab", off_text(mesh) + sep + psb_labels_text(mesh));
    write_text(out / "fuzz_partnet/shape.partnet", partnet_shape_text(mesh, smallest->object_class, sep));

    // A database of two models, whole and as its raw sections; a vocabulary.
    database::Database two;
    two.meta = db.meta;
    two.models = {small_model(db.models[0], 24), small_model(db.models[1], 24)};
    const fs::path scratch = fuzz::scratch_folder() / "seed.s2db";
    database::write_database(scratch, two);
    write_text(out / "fuzz_s2db/two-models.s2db", bytes_of(scratch));
    io::SectionFile sections = io::SectionFile::read(scratch, "S2DB", database::kDatabaseFormatVersion);
    auto raw = [&](const char* name) {
        const auto& b = sections.get(name);
        return std::string(b.begin(), b.end());
    };
    write_text(out / "fuzz_s2db_sections/two-models", raw("meta") + sep + raw("models"));
    two.views = database::build_view_data(two.models, testing::small_view_params(2, 64, 8, 2000, 2));
    database::write_database(scratch, two);  // with small views: 2 directions, 64 px, 8 words
    sections = io::SectionFile::read(scratch, "S2DB", database::kDatabaseFormatVersion);
    write_text(out / "fuzz_s2db_sections/with-views", raw("meta") + sep + raw("models") + sep + raw("views"));
    // A shard's sections: the same, with its models' light fields.
    database::Database shard = two;
    shard.meta.shard = database::ShardRecord{
        .index = 0, .count = 2, .vocabularies = "0", .collection = "0", .listed = {4}, .places = {{0, 0}, {0, 2}}};
    for (size_t m = 0; m < shard.models.size(); ++m)
        shard.light_fields.push_back(std::vector<float>(450, 0.5f + float(m)));
    database::write_database(scratch, shard);
    sections = io::SectionFile::read(scratch, "S2DB", database::kDatabaseFormatVersion);
    write_text(out / "fuzz_s2db_sections/shard",
               raw("meta") + sep + raw("models") + sep + raw("views") + sep + raw("light_fields"));
    fs::create_directories(out / "fuzz_s2dv");
    index::write_vocabulary(out / "fuzz_s2dv/sketch.s2dv", db.views->vocabularies[0]);
    // A vocabulary set (s2d vocabularies): the small views' parameters, common views and vocabularies.
    database::VocabularySet set;
    set.trained = *two.views;
    set.trained.words.clear();
    set.created_by = "make_seeds";
    set.collection = {{"id", "0"}, {"sample", 2}};
    fs::create_directories(out / "fuzz_vocabulary_set");
    database::write_vocabulary_set(out / "fuzz_vocabulary_set/small.s2dvs", set);

    // A line picture: a square and its diagonal, dark on white, as the PNG a scanner gives.
    const int size = 64;
    std::vector<uint8_t> mask(size * size, 0);
    for (int i = 8; i < 56; ++i)
        mask[8 * size + i] = mask[55 * size + i] = mask[i * size + 8] = mask[i * size + 55] = mask[i * size + i] = 255;
    fs::create_directories(out / "fuzz_line_picture");
    image::write_png(out / "fuzz_line_picture/square.png", image::mask_to_drawing(mask, size));

    // A design script and the session it makes.
    const std::string script = R"({"format": "s2d-design-script", "version": 1, "steps": [
  {"op": "class", "class": "chair"}, {"op": "view", "azimuth": 30, "elevation": 20},
  {"op": "label", "label": "seat"}, {"op": "trace", "label": "seat", "seed": 1}, {"op": "choose", "rank": 0},
  {"op": "label", "label": "back"}, {"op": "trace", "label": "back", "seed": 2}, {"op": "erase_stroke", "index": 0},
  {"op": "undo"}, {"op": "redo"}, {"op": "choose", "rank": 0}, {"op": "suggestion", "index": 0},
  {"op": "lambda", "lambda1": 0.5, "lambda2": 0.5}, {"op": "export", "name": "chair"}]})";
    write_text(out / "fuzz_design_script/chair.json", script);
    const fs::path script_file = fuzz::scratch_folder() / "script.json";
    io::write_file_atomically(script_file, script);
    session::Session session(index);
    session::ScriptOptions options;
    options.out_dir = fuzz::scratch_folder() / "out";
    fs::create_directories(options.out_dir);
    options.step_pictures = false;
    session::run_script(session, session::read_script(script_file), fuzz::scratch_folder(), options);
    // The session seed: that session's steps with the first two strokes of each label, each cut
    // to at most 8 points at a tenth of a pixel, replayed. Every stroke a session holds is a
    // retrieval when it loads; the whole session (17 strokes, 34 KB) made fuzz_session's
    // grown corpus replay at 146 ms an input; from this one (2 KB) a run averaged 470 a second.
    std::vector<nlohmann::json> steps;
    int strokes_of_label = 0;
    for (nlohmann::json step : session.steps()) {
        if (step["op"] == "label") strokes_of_label = 0;
        if (step["op"] == "stroke") {
            if (++strokes_of_label > 2) continue;
            const nlohmann::json& points = step["points"];
            nlohmann::json kept = nlohmann::json::array();
            const size_t stride = std::max<size_t>(1, (points.size() + 7) / 8);
            for (size_t i = 0; i < points.size(); i += stride)
                kept.push_back({std::round(points[i][0].get<double>() * 10) / 10,
                                std::round(points[i][1].get<double>() * 10) / 10});
            step["points"] = kept;
        }
        steps.push_back(step);
    }
    write_text(out / "fuzz_session/chair.json", session::Session::replay(index, steps, steps.size()).to_json_text());
    std::printf("make_seeds: seeds written under %s\n", out.c_str());
    return 0;
}
