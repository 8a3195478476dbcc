// The build's sources as a user has them: Labeled PSB folders with any subset of categories,
// COSEG folders (the real sample, and files the test writes), OBJ and glTF folders whose part
// names label the parts, mixed in one build; and the error for a folder that is none of them.
#include <fstream>

#include <gtest/gtest.h>

#include "database/build.h"
#include "database/generator.h"
#include "database/sources.h"
#include "tests/support/small_views.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using testing::error_of;

namespace fs = std::filesystem;
using database::ObjectClass;
using database::SourceKind;

// A generated model written as OBJ, one group per piece (named "seat", "legs.2", ...).
void write_obj_model(const fs::path& file, ObjectClass c, int index) {
    database::GeneratedModel g = database::generate_model(c, index, {});
    std::ofstream out(file);
    size_t base = 1;
    for (const geometry::NamedMesh& piece : g.pieces) {
        out << "g " << piece.name << "\n";
        for (const glm::vec3& v : piece.mesh.positions) out << "v " << v.x << " " << v.y << " " << v.z << "\n";
        for (const glm::uvec3& f : piece.mesh.faces)
            out << "f " << f.x + base << " " << f.y + base << " " << f.z + base << "\n";
        base += piece.mesh.positions.size();
    }
}

// A generated model as COSEG files: one OFF mesh and one integer label per face.
void write_coseg_model(const fs::path& off, const fs::path& seg, ObjectClass c, int index,
                       const std::map<std::string, int>& ids) {
    database::GeneratedModel g = database::generate_model(c, index, {});
    geometry::Mesh mesh;
    std::vector<int> labels;
    for (const geometry::NamedMesh& piece : g.pieces) {
        geometry::append(mesh, piece.mesh);
        labels.resize(mesh.faces.size(), ids.at(database::label_of_node(piece.name)));
    }
    std::ofstream o(off);
    o << "OFF\n" << mesh.positions.size() << " " << mesh.faces.size() << " 0\n";
    for (const glm::vec3& v : mesh.positions) o << v.x << " " << v.y << " " << v.z << "\n";
    for (const glm::uvec3& f : mesh.faces) o << "3 " << f.x << " " << f.y << " " << f.z << "\n";
    std::ofstream s(seg);
    for (int l : labels) s << l << "\n";
}

size_t count_label(const std::vector<database::Model>& models, const std::string& label) {
    size_t n = 0;
    for (const database::Model& m : models) n += m.parts_labelled(label).size();
    return n;
}

TEST(Sources, AFolderOfNoKnownKindSaysWhatWasLookedForAndFound) {
    fs::path dir = testing::fresh_scratch_dir("not-a-source");
    std::ofstream(dir / "notes.txt") << "hello";
    fs::create_directories(dir / "misc");
    std::string e = error_of([&] { database::detect_source({.path = dir}); });
    EXPECT_NE(e.find("not-a-source: not a source s2d can build from"), std::string::npos) << e;
    EXPECT_NE(e.find("Looked for: a Labeled PSB folder"), std::string::npos) << e;
    EXPECT_NE(e.find("COSEG"), std::string::npos) << e;
    EXPECT_NE(e.find("Found: 1 .txt file, 1 folder (misc/)"), std::string::npos) << e;
    EXPECT_NE(error_of([&] { database::detect_source({.path = dir / "nothing-here"}); }).find("no such file or folder"),
              std::string::npos);
}

TEST(Sources, ObjFoldersTakeTheirClassFromTheFolderOrAsked) {
    fs::path dir = testing::fresh_scratch_dir("my-chairs");
    for (int i = 0; i < 2; ++i) write_obj_model(dir / ("c" + std::to_string(i) + ".obj"), ObjectClass::Chair, i);
    database::DetectedSource d = database::detect_source({.path = dir});
    EXPECT_EQ(d.kind, SourceKind::ObjFolder);
    ASSERT_EQ(d.units.size(), 1u);
    EXPECT_EQ(d.units[0].object_class, ObjectClass::Chair);
    database::ImportedSource s = database::import_source({.path = dir}, {}, {});
    ASSERT_EQ(s.models.size(), 2u);
    EXPECT_EQ(s.models[0].name, "my-chairs/c0");
    EXPECT_EQ(count_label(s.models, "seat"), 2u);
    EXPECT_EQ(count_label(s.models, "back"), 2u);
    EXPECT_EQ(s.record.kind, "obj-folder");

    // A folder whose name names no class needs --class; class-named subfolders need none.
    fs::path things = testing::fresh_scratch_dir("things");
    write_obj_model(things / "a.obj", ObjectClass::Table, 0);
    std::string e = error_of([&] { database::detect_source({.path = things}); });
    EXPECT_NE(e.find("things: obj-folder models, but no class in the folder's name; name it with --class"),
              std::string::npos)
        << e;
    EXPECT_EQ(database::import_source({.path = things, .object_class = ObjectClass::Table}, {}, {}).models.size(), 1u);
    fs::path by_class = testing::fresh_scratch_dir("collection");
    fs::create_directories(by_class / "tables");
    fs::create_directories(by_class / "lamp");
    write_obj_model(by_class / "tables" / "t.obj", ObjectClass::Table, 1);
    write_obj_model(by_class / "lamp" / "l.obj", ObjectClass::Lamp, 0);
    database::ImportedSource both = database::import_source({.path = by_class}, {}, {});
    ASSERT_EQ(both.models.size(), 2u);
    EXPECT_EQ(both.models[0].object_class, ObjectClass::Lamp);
    EXPECT_EQ(both.models[1].object_class, ObjectClass::Table);
}

TEST(Sources, GltfFilesKeepTheClassTheirSceneNamesWhateverTheFolderSays) {
    fs::path dir = testing::fresh_scratch_dir("chairs-and-more");  // the folder's name speaks of chairs
    database::GeneratedModel table = database::generate_model(ObjectClass::Table, 0, {});
    geometry::write_gltf(dir / "t.glb", table.pieces, {{"s2d_class", "table"}, {"s2d_frame", "y-up z-front"}});
    database::GeneratedModel chair = database::generate_model(ObjectClass::Chair, 0, {});
    geometry::write_gltf(dir / "u.glb", chair.pieces);  // no class in the scene: the folder's
    database::ImportedSource s = database::import_source({.path = dir}, {}, {});
    ASSERT_EQ(s.models.size(), 2u);
    EXPECT_EQ(s.models[0].object_class, ObjectClass::Table);
    EXPECT_EQ(s.models[1].object_class, ObjectClass::Chair);
    // --class overrides both: the table's parts are then no chair's.
    std::string e =
        error_of([&] { database::import_source({.path = dir, .object_class = ObjectClass::Chair}, {}, {}); });
    EXPECT_NE(e.find("t.glb: part name 'top' gives label 'top', which is no chair label"), std::string::npos) << e;
}

TEST(Sources, CosegFoldersSideBySideOrAsShapesAndGt) {
    fs::path dir = testing::fresh_scratch_dir("coseg-vases");
    std::map<std::string, int> ids = {{"body", 1}, {"neck", 2}, {"handle", 3}, {"base", 4}};
    write_coseg_model(dir / "0.off", dir / "0.seg", ObjectClass::Vase, 0, ids);
    write_coseg_model(dir / "1.off", dir / "1.seg", ObjectClass::Vase, 1, ids);
    database::DetectedSource d = database::detect_source({.path = dir});
    EXPECT_EQ(d.kind, SourceKind::Coseg);
    ASSERT_EQ(d.units.size(), 1u);
    EXPECT_EQ(d.units[0].object_class, ObjectClass::Vase);
    // COSEG vase ids have no default meaning: the error names the id and the class.
    std::string e = error_of([&] { database::import_source({.path = dir}, {}, {}); });
    EXPECT_NE(e.find("0.off: label '"), std::string::npos) << e;
    EXPECT_NE(e.find("' has no mapping to a vase label"), std::string::npos) << e;
    fs::path mapping = dir.parent_path() / "vase-mapping.json";
    std::ofstream(mapping) << R"({"vase": {"1": "body", "2": "neck", "3": "handle", "4": "base"}})";
    database::ImportedSource s = database::import_source({.path = dir, .mapping = mapping}, {}, {});
    ASSERT_EQ(s.models.size(), 2u);
    EXPECT_EQ(count_label(s.models, "body"), 2u);
    EXPECT_GE(count_label(s.models, "base"), 1u);
}

TEST(Sources, TheRealCosegSample) {
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present";
    fs::path dir = *testing::datasets_dir() / "coseg-chairs-sample";
    database::DetectedSource d = database::detect_source({.path = dir});
    EXPECT_EQ(d.kind, SourceKind::Coseg);
    ASSERT_EQ(d.units.size(), 1u);
    EXPECT_EQ(d.units[0].dir.filename(), "Data");
    EXPECT_EQ(d.units[0].object_class, ObjectClass::Chair);  // from "coseg-chairs-sample"
    database::ImportedSource s = database::import_source({.path = dir}, {}, {});
    EXPECT_EQ(s.models.size(), 5u);
    EXPECT_EQ(count_label(s.models, "seat"), 5u);
    EXPECT_GE(count_label(s.models, "back"), 4u);  // shape 0 has no back
}

// A Labeled PSB folder holding only some categories, made of links to the real files.
fs::path psb_subset(const std::vector<std::pair<std::string, std::vector<int>>>& categories) {
    fs::path dir = testing::fresh_scratch_dir("psb-subset");
    fs::path psb = *testing::datasets_dir() / "labeled-psb";
    for (const auto& [category, ids] : categories) {
        fs::create_directories(dir / category);
        for (int id : ids)
            for (const std::string& f : {std::to_string(id) + ".off", std::to_string(id) + "_labels.txt"})
                fs::create_symlink(psb / category / f, dir / category / f);
    }
    return dir;
}

TEST(Sources, LabeledPsbWithSomeCategoriesOnly) {
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present";
    fs::path dir = psb_subset({{"Chair", {101, 102}}, {"Table", {141}}});
    database::ImportedSource s = database::import_source({.path = dir}, {}, {});
    ASSERT_EQ(s.models.size(), 3u);
    EXPECT_EQ(s.models[0].name, "Chair/101");
    EXPECT_EQ(s.models[2].object_class, ObjectClass::Table);
    std::string e = error_of([&] { database::detect_source({.path = dir, .categories = {"Airplane"}}); });
    EXPECT_NE(e.find("Airplane: no such category folder (present: Chair, Table)"), std::string::npos) << e;
}

TEST(Sources, MixedSourcesInOneBuild) {
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present";
    fs::path psb = psb_subset({{"Chair", {103}}});
    fs::path obj = testing::fresh_scratch_dir("mixed-tables");
    write_obj_model(obj / "t.obj", ObjectClass::Table, 2);
    database::BuildRequest request;
    request.sources = {{.path = psb}, {.path = obj}, {.generator = database::GeneratorParams{.count = 6}}};
    request.views = testing::small_view_params(2, 96, 12, 3000, 3);
    database::Database db = database::build_database(request);
    ASSERT_EQ(db.meta.sources.size(), 3u);
    EXPECT_EQ(db.meta.sources[0].kind, "labeled-psb");
    EXPECT_EQ(db.meta.sources[1].kind, "obj-folder");
    EXPECT_EQ(db.meta.sources[2].kind, "generator");
    EXPECT_EQ(db.models.size(), 1u + 1u + 6u);
    EXPECT_EQ(db.meta.styles.size(), 6u);  // the generated models' styles, nothing invented for the others
    ASSERT_TRUE(db.views.has_value());
    EXPECT_EQ(db.views->words.size(), db.models.size());
    EXPECT_TRUE(db.meta.representative(ObjectClass::Table).has_value());
}

}  // namespace
}  // namespace s2d
