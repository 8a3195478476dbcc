// PartNet's data_v0 layout as the build reads it: shape folders the test writes in that format
// (a hierarchy deeper than s2d's labels, is-a levels, parts no label maps, two-sided meshes),
// the user's mapping on top of the default, hostile folders, and the real shape of
// ../shared/datasets/partnet-sample when it is present.
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include "database/generator.h"
#include "database/import_partnet.h"
#include "database/sources.h"
#include "engine/geometry/mesh.h"
#include "engine/geometry/one_sided.h"
#include "engine/geometry/primitives.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using testing::error_of;
namespace fs = std::filesystem;
using database::ObjectClass;
using nlohmann::json;

// An OBJ as PartNet writes it: every triangle twice, once per winding.
void write_two_sided_obj(const fs::path& file, const geometry::Mesh& mesh) {
    std::ofstream out(file);
    for (const glm::vec3& v : mesh.positions) out << "v " << v.x << " " << v.y << " " << v.z << "\n";
    for (const glm::uvec3& f : mesh.faces) {
        out << "f " << f.x + 1 << " " << f.y + 1 << " " << f.z + 1 << "\n";
        out << "f " << f.x + 1 << " " << f.z + 1 << " " << f.y + 1 << "\n";
    }
}

struct ShapeWriter {
    fs::path dir;
    int next_obj = 1;
    int next_id = 1;
    // A leaf holding one obj with `mesh`.
    json leaf(const std::string& name, const geometry::Mesh& mesh) {
        const std::string obj = "original-" + std::to_string(next_obj++);
        write_two_sided_obj(dir / "objs" / (obj + ".obj"), mesh);
        return {{"text", name}, {"name", name}, {"id", next_id++}, {"objs", {obj}}};
    }
    json inner(const std::string& name, std::vector<json> children) {
        return {{"text", name}, {"name", name}, {"id", next_id++}, {"children", children}};
    }
    void finish(const std::string& category, const std::string& anno, json root) {
        root["id"] = 0;
        std::ofstream(dir / "result.json") << json::array({root}).dump();
        std::ofstream(dir / "meta.json")
            << json{{"model_id", "x"}, {"anno_id", anno}, {"version", "2"}, {"model_cat", category}}.dump();
    }
};

ShapeWriter start_shape(const fs::path& dir) {
    fs::create_directories(dir / "objs");
    return ShapeWriter{dir};
}

// A generated chair in PartNet's hierarchy: seat, back and arms one level down as PartNet has
// them, the legs two levels down under an is-a node, and a footrest (which no default entry maps:
// its own "chair_seat" is no chair seat).
void write_chair(const fs::path& dir, int index, bool footrest) {
    database::GeneratedModel g = database::generate_model(ObjectClass::Chair, index, {});
    ShapeWriter w = start_shape(dir);
    std::map<std::string, std::vector<json>> by_label;
    for (const geometry::NamedMesh& piece : g.pieces) {
        const std::string label = database::label_of_node(piece.name);
        const std::string leaf_name = label == "seat"   ? "seat_surface"
                                      : label == "back" ? "back_surface"
                                      : label == "legs" ? "leg"
                                                        : "arm_sofa_style";
        by_label[label].push_back(w.leaf(leaf_name, piece.mesh));
    }
    std::vector<json> children;
    children.push_back(w.inner("chair_seat", by_label["seat"]));
    children.push_back(w.inner("chair_back", by_label["back"]));
    children.push_back(w.inner("chair_base", {w.inner("regular_leg_base", by_label["legs"])}));
    if (by_label.count("armrest")) children.push_back(w.inner("chair_arm", by_label["armrest"]));
    if (footrest) {
        geometry::Mesh box = geometry::make_box({-0.2f, 0.0f, 0.5f}, {0.2f, 0.1f, 0.8f}, 1);
        children.push_back(w.inner("footrest", {w.inner("chair_seat", {w.leaf("seat_surface", box)})}));
    }
    w.finish("Chair", std::to_string(1000 + index), w.inner("chair", children));
}

size_t faces_labelled(const database::Model& m, const std::string& label) {
    size_t n = 0;
    for (int p : m.parts_labelled(label)) n += m.parts[size_t(p)].mesh.faces.size();
    return n;
}

TEST(OneSided, ATwoSidedScrambledBoxBecomesOneClosedOutwardBox) {
    geometry::Mesh box = geometry::make_box({0, 0, 0}, {1, 2, 3}, 1);
    geometry::Mesh two = box;
    // Each triangle's twin, and half the originals turned, all in another order.
    for (size_t f = 0; f < box.faces.size(); ++f) {
        glm::uvec3 t = box.faces[f];
        two.faces.push_back({t.x, t.z, t.y});
        if (f % 2) two.faces[f] = {t.x, t.z, t.y};
    }
    std::reverse(two.faces.begin(), two.faces.end());
    geometry::OneSidedReport report;
    geometry::Mesh one = geometry::make_one_sided(two, &report);
    EXPECT_EQ(one.faces.size(), box.faces.size());
    EXPECT_EQ(report.duplicate_faces, box.faces.size());
    EXPECT_EQ(report.components, 1u);
    EXPECT_TRUE(geometry::is_closed(one));
    // Wound consistently: every directed edge once; outward: positive volume.
    std::set<std::pair<uint32_t, uint32_t>> directed;
    double volume = 0.0;
    for (const glm::uvec3& f : one.faces) {
        for (int i = 0; i < 3; ++i) EXPECT_TRUE(directed.insert({f[i], f[(i + 1) % 3]}).second);
        volume += glm::dot(glm::dvec3(one.positions[f.x]),
                           glm::cross(glm::dvec3(one.positions[f.y]), glm::dvec3(one.positions[f.z]))) /
                  6.0;
    }
    EXPECT_NEAR(volume, 6.0, 1e-4);
}

TEST(PartNet, ShapesTakeLabelsAtTheLevelTheirNamesAppearAndReportWhatNothingMaps) {
    fs::path root = testing::fresh_scratch_dir("partnet-chairs");
    write_chair(root / "1000", 0, true);
    write_chair(root / "1001", 1, true);
    write_chair(root / "1002", 2, false);
    database::DetectedSource d = database::detect_source({.path = root});
    EXPECT_EQ(d.kind, database::SourceKind::PartNet);
    EXPECT_EQ(d.units.size(), 3u);

    database::ImportReport report;
    database::ImportedSource s = database::import_source({.path = root}, {}, {}, &report);
    ASSERT_EQ(s.models.size(), 3u);
    EXPECT_EQ(s.record.kind, "partnet");
    for (size_t i = 0; i < 3; ++i) {
        const database::Model& m = s.models[i];
        database::GeneratedModel g = database::generate_model(ObjectClass::Chair, int(i), {});
        EXPECT_EQ(m.name, "partnet/" + std::to_string(1000 + i));
        EXPECT_EQ(m.object_class, ObjectClass::Chair);
        // Every generated piece is there once (the two-sided copies made one-sided), under its label.
        std::map<std::string, size_t> want;
        for (const geometry::NamedMesh& piece : g.pieces)
            want[database::label_of_node(piece.name)] += piece.mesh.faces.size();
        for (const auto& [label, faces] : want) EXPECT_EQ(faces_labelled(m, label), faces) << m.name << " " << label;
    }
    EXPECT_EQ(report.left_out.size(), 1u);
    EXPECT_EQ(report.left_out["chair/footrest"], 2u);
    bool said = false;
    for (const std::string& w : report.warnings)
        said |= w.find("parts no label maps, left out: chair/footrest (2 shapes)") != std::string::npos;
    EXPECT_TRUE(said);
}

TEST(PartNet, AMappingFileAddsNamesOnTopOfTheDefault) {
    fs::path root = testing::fresh_scratch_dir("partnet-mapped");
    write_chair(root / "1000", 0, true);
    std::ofstream(root.parent_path() / "partnet-mapping.json") << R"({"chair": {"footrest": "legs"}})";
    database::ImportReport report;
    database::ImportedSource s = database::import_source(
        {.path = root, .mapping = root.parent_path() / "partnet-mapping.json"}, {}, {}, &report);
    ASSERT_EQ(s.models.size(), 1u);
    database::GeneratedModel g = database::generate_model(ObjectClass::Chair, 0, {});
    size_t legs = 0;
    for (const geometry::NamedMesh& piece : g.pieces)
        if (database::label_of_node(piece.name) == "legs") legs += piece.mesh.faces.size();
    EXPECT_EQ(faces_labelled(s.models[0], "legs"), legs + 12);  // the footrest's box joins the legs
    EXPECT_GT(faces_labelled(s.models[0], "seat"), 0u);         // the default still labels the rest
    EXPECT_TRUE(report.left_out.empty());
}

TEST(PartNet, TablesAreLabelledThroughTheirIsALevel) {
    fs::path root = testing::fresh_scratch_dir("partnet-tables");
    ShapeWriter w = start_shape(root / "2000");
    json top =
        w.inner("tabletop", {w.leaf("tabletop_surface", geometry::make_box({-1, 0.9f, -0.6f}, {1, 1, 0.6f}, 2))});
    std::vector<json> legs;
    for (int i = 0; i < 4; ++i) {
        float x = i % 2 ? 0.8f : -0.8f, z = i / 2 ? 0.4f : -0.4f;
        legs.push_back(w.leaf("leg", geometry::make_box({x - 0.05f, 0, z - 0.05f}, {x + 0.05f, 0.9f, z + 0.05f}, 1)));
    }
    json base = w.inner("table_base", {w.inner("regular_leg_base", legs)});
    json object = w.inner("object", {w.leaf("book", geometry::make_box({0, 1, 0}, {0.2f, 1.05f, 0.3f}, 1))});
    w.finish("Table", "2000", w.inner("table", {w.inner("regular_table", {top, base, object})}));
    database::ImportReport report;
    database::ImportedSource s = database::import_source({.path = root}, {}, {}, &report);
    ASSERT_EQ(s.models.size(), 1u);
    EXPECT_EQ(s.models[0].object_class, ObjectClass::Table);
    EXPECT_EQ(s.models[0].parts_labelled("top").size(), 1u);
    ASSERT_EQ(s.models[0].parts_labelled("legs").size(), 1u);
    EXPECT_EQ(s.models[0].parts[size_t(s.models[0].parts_labelled("legs")[0])].pieces.size(), 4u);
    EXPECT_EQ(report.left_out["table/regular_table/object"], 1u);
}

TEST(PartNet, CategoriesWithoutS2dLabelsAreSkippedAndSaidSo) {
    fs::path root = testing::fresh_scratch_dir("partnet-mixed");
    write_chair(root / "1000", 0, false);
    ShapeWriter w = start_shape(root / "3000");
    w.finish("Bag", "3000", w.inner("bag", {w.leaf("bag_body", geometry::make_box({0, 0, 0}, {1, 1, 1}, 1))}));
    database::ImportReport report;
    database::ImportedSource s = database::import_source({.path = root}, {}, {}, &report);
    EXPECT_EQ(s.models.size(), 1u);
    bool said = false;
    for (const std::string& w2 : report.warnings)
        said |= w2.find("1 PartNet shape of category 'Bag' skipped") != std::string::npos;
    EXPECT_TRUE(said);
    // Only a category s2d has no labels for: an error, not an empty database.
    std::string e = error_of([&] { database::import_source({.path = root, .categories = {"bag"}}, {}, {}); });
    EXPECT_NE(e.find("none of a category s2d can import"), std::string::npos) << e;
}

TEST(PartNet, HostileFoldersAreRefusedNamingTheFileAndWhatIsWrong) {
    fs::path root = testing::fresh_scratch_dir("partnet-hostile");
    auto shape = [&](const std::string& name, const std::string& result, const std::string& meta) {
        fs::path dir = root / name;
        fs::create_directories(dir / "objs");
        std::ofstream(dir / "result.json") << result;
        std::ofstream(dir / "meta.json") << meta;
        return dir;
    };
    const std::string chair_meta = R"({"model_cat": "Chair", "anno_id": "1"})";
    auto refused = [&](const fs::path& dir) {
        return error_of([&] {
            database::import_partnet_shape(database::read_partnet_shape(dir), ObjectClass::Chair,
                                           {.mapping = database::partnet_mapping()});
        });
    };
    std::string e = refused(
        shape("escape", R"([{"name": "chair", "children": [{"name": "chair_seat", "objs": ["../../../etc/passwd"]}]}])",
              chair_meta));
    EXPECT_NE(e.find("escape/result.json: chair/chair_seat: \"../../../etc/passwd\" is no obj name"), std::string::npos)
        << e;
    e = refused(shape("not-array", R"({"name": "chair"})", chair_meta));
    EXPECT_NE(e.find("not-array/result.json: expected an array holding the one root node"), std::string::npos) << e;
    e = refused(shape("no-cat", R"([{"name": "chair"}])", R"({"anno_id": "1"})"));
    EXPECT_NE(e.find("no-cat/meta.json: no \"model_cat\""), std::string::npos) << e;
    e = refused(shape("number-cat", R"([{"name": "chair"}])", R"({"model_cat": 3})"));
    EXPECT_NE(e.find("number-cat/meta.json: \"model_cat\" is not a string"), std::string::npos) << e;
    e = refused(shape("no-mesh", R"([{"name": "chair", "children": [{"name": "chair_seat", "objs": ["original-1"]}]}])",
                      chair_meta));
    EXPECT_NE(e.find("no-mesh/objs/original-1.obj"), std::string::npos) << e;
    e = refused(shape(
        "twice",
        R"([{"name": "chair", "children": [{"name": "chair_seat", "objs": ["a"]}, {"name": "chair_back", "objs": ["a"]}]}])",
        chair_meta));
    EXPECT_NE(e.find("twice/result.json: obj 'a' is listed twice"), std::string::npos) << e;
    e = refused(
        shape("nothing-maps", R"([{"name": "chair", "children": [{"name": "cushion", "objs": ["a"]}]}])", chair_meta));
    EXPECT_NE(e.find("nothing-maps: no part maps to a chair label (parts: chair/cushion)"), std::string::npos) << e;
    e = refused(shape("name-type", R"([{"name": "chair", "children": [{"name": 7}]}])", chair_meta));
    EXPECT_NE(e.find("name-type/result.json: a node under chair has no \"name\" string"), std::string::npos) << e;
}

// The one real data_v0 shape of the sample: a mug (body and handle), imported as a vase.
TEST(PartNet, TheRealSampleMugImportsAsAVaseWithBodyAndHandle) {
    auto datasets = testing::datasets_dir();
    if (!datasets || !fs::exists(*datasets / "partnet-sample" / "8554" / "result.json"))
        GTEST_SKIP() << "partnet-sample not present";
    const fs::path source = *datasets / "partnet-sample";
    // Without --class, a mug is of no s2d class: skipped, and said so.
    std::string e = error_of([&] { database::import_source({.path = source}, {}, {}); });
    EXPECT_NE(e.find("none of a category s2d can import"), std::string::npos) << e;
    database::ImportReport report;
    database::ImportedSource s = database::import_source(
        {.path = source, .object_class = ObjectClass::Vase, .categories = {"Mug"}}, {}, {}, &report);
    ASSERT_EQ(s.models.size(), 1u);
    const database::Model& m = s.models[0];
    EXPECT_EQ(m.name, "partnet/8554");
    EXPECT_EQ(m.parts_labelled("body").size(), 1u);
    EXPECT_EQ(m.parts_labelled("handle").size(), 1u);
    // The README counts 1240 + 376 faces, every one with its reversed twin: half are kept.
    EXPECT_EQ(faces_labelled(m, "body") + faces_labelled(m, "handle"), (1240 + 376) / 2);
    EXPECT_TRUE(report.left_out.empty());
}

}  // namespace
}  // namespace s2d
