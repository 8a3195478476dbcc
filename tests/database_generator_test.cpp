// The procedural default collection: deterministic, varied, styled, and its relations (symmetric
// pairs, contacts) found by the same analysis that real data goes through, where the truth is
// known by construction. Also the glTF files it is written as.
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "database/generator.h"
#include "database/import_gltf.h"
#include "engine/geometry/gltf_io.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using database::GeneratedModel;
using database::ObjectClass;

TEST(Generator, IsDeterministicAndCoversEveryClass) {
    database::GeneratorParams params;
    params.count = 60;
    std::vector<GeneratedModel> a = database::generate_collection(params), b = database::generate_collection(params);
    ASSERT_EQ(a.size(), 60u);
    std::set<ObjectClass> classes;
    for (size_t i = 0; i < a.size(); ++i) {
        classes.insert(a[i].object_class);
        ASSERT_EQ(a[i].pieces.size(), b[i].pieces.size());
        for (size_t k = 0; k < a[i].pieces.size(); ++k) EXPECT_EQ(a[i].pieces[k].mesh.positions, b[i].pieces[k].mesh.positions);
        EXPECT_EQ(a[i].style, b[i].style);
        for (const auto& p : a[i].pieces) {
            EXPECT_TRUE(geometry::is_closed(p.mesh)) << a[i].name << " " << p.name << " is not closed";
            EXPECT_GT(p.mesh.faces.size(), 40u) << a[i].name << " " << p.name;
        }
    }
    EXPECT_EQ(classes.size(), 6u);
    params.seed = 2;
    EXPECT_NE(database::generate_collection(params)[0].pieces[0].mesh.positions, a[0].pieces[0].mesh.positions);
}

TEST(Generator, StylesVaryAndFollowTheFamilyMostly) {
    database::GeneratorParams params;
    params.count = 300;
    std::map<std::string, int> seats, backs;
    int coherent = 0, chairs = 0;
    for (const GeneratedModel& g : database::generate_collection(params)) {
        if (g.object_class != ObjectClass::Chair) continue;
        ++chairs;
        seats[g.style["seat"]]++;
        backs[g.style["back"]]++;
        std::string family = g.style["family"];
        bool round_family = family.starts_with("round");
        coherent += (g.style["seat"] == "round") == round_family;
    }
    EXPECT_EQ(seats.size(), 2u);
    EXPECT_EQ(backs.size(), 3u);
    // With coherence 0.85 (plus chance agreement) most seats follow the family.
    EXPECT_GT(coherent, chairs * 8 / 10);
}

TEST(Generator, AnalysisFindsTheKnownRelations) {
    database::GeneratorParams params;
    params.count = 60;
    std::filesystem::path dir = testing::scratch_dir() / "generated";
    std::filesystem::create_directories(dir);
    int checked_pairs = 0;
    for (const GeneratedModel& g : database::generate_collection(params)) {
        std::filesystem::path file = dir / (g.name.substr(g.name.find('/') + 1) + ".glb");
        geometry::write_gltf(file, g.pieces, {{"s2d_class", database::class_name(g.object_class)}, {"s2d_frame", "y-up z-front"}});
        database::Model m = database::import_gltf_model(file, std::nullopt, {});
        // Every generated model is built mirror-symmetric about x = 0.
        EXPECT_TRUE(m.symmetry.found) << m.name << " error " << m.symmetry.error;
        EXPECT_GT(std::abs(m.symmetry.plane.normal.x), 0.99f) << m.name;
        // Pieces named ".left"/".right" become a symmetric pair of parts.
        std::map<std::string, int> sided;
        for (const auto& p : g.pieces)
            if (p.name.find(".left") != std::string::npos) sided[database::label_of_node(p.name)]++;
        for (auto [label, n] : sided) {
            std::vector<int> parts = m.parts_labelled(label);
            ASSERT_EQ(parts.size(), 2u) << m.name << " " << label;
            EXPECT_EQ(m.parts[size_t(parts[0])].counterpart, parts[1]) << m.name << " " << label;
            ++checked_pairs;
        }
        // Parts built to touch have contacts; every part touches some other.
        for (size_t p = 0; p < m.parts.size(); ++p) EXPECT_FALSE(m.neighbours(int(p)).empty()) << m.name << " " << m.parts[p].label;
    }
    EXPECT_GT(checked_pairs, 20);
}

TEST(Generator, ChairContactsAreWhereThePartsMeet) {
    database::GeneratorParams params;
    GeneratedModel g = database::generate_model(ObjectClass::Chair, 3, params);
    std::filesystem::path file = testing::scratch_dir() / "chair3.glb";
    geometry::write_gltf(file, g.pieces, {{"s2d_class", "chair"}, {"s2d_frame", "y-up z-front"}});
    database::Model m = database::import_gltf_model(file, std::nullopt, {});
    int seat = m.parts_labelled("seat")[0], legs = m.parts_labelled("legs")[0], back = m.parts_labelled("back")[0];
    std::vector<int> n = m.neighbours(seat);
    EXPECT_TRUE(std::find(n.begin(), n.end(), legs) != n.end());
    EXPECT_TRUE(std::find(n.begin(), n.end(), back) != n.end());
    // The legs never touch the back.
    std::vector<int> nb = m.neighbours(back);
    EXPECT_TRUE(std::find(nb.begin(), nb.end(), legs) == nb.end());
}

TEST(Gltf, WritesAndReadsNamedNodes) {
    GeneratedModel g = database::generate_model(ObjectClass::Airplane, 0, {});
    for (const char* ext : {".glb", ".gltf"}) {
        std::filesystem::path file = testing::scratch_dir() / (std::string("plane") + ext);
        geometry::write_gltf(file, g.pieces, {{"s2d_class", "airplane"}});
        geometry::GltfScene scene = geometry::read_gltf(file);
        ASSERT_EQ(scene.nodes.size(), g.pieces.size()) << ext;
        EXPECT_EQ(scene.extras["s2d_class"], "airplane");
        for (size_t i = 0; i < g.pieces.size(); ++i) {
            EXPECT_EQ(scene.nodes[i].name, g.pieces[i].name);
            EXPECT_EQ(scene.nodes[i].mesh.faces, g.pieces[i].mesh.faces);
            EXPECT_EQ(scene.nodes[i].mesh.positions.size(), g.pieces[i].mesh.positions.size());
        }
    }
}

TEST(Gltf, BadFilesAndNamesGiveClearErrors) {
    std::filesystem::path junk = testing::scratch_dir() / "junk.glb";
    std::ofstream(junk) << "not a gltf";
    try {
        geometry::read_gltf(junk);
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("junk.glb: cannot load glTF"), std::string::npos) << e.what();
    }
    // Nodes without names, and names that are no label, are refused naming the file.
    GeneratedModel g = database::generate_model(ObjectClass::Vase, 0, {});
    g.pieces[0].name = "";
    std::filesystem::path unnamed = testing::scratch_dir() / "unnamed.glb";
    geometry::write_gltf(unnamed, g.pieces, {{"s2d_class", "vase"}});
    try {
        database::import_gltf_model(unnamed, std::nullopt, {});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("unnamed.glb: node 0 has no name"), std::string::npos) << e.what();
    }
    g.pieces[0].name = "lid";
    std::filesystem::path odd = testing::scratch_dir() / "odd.glb";
    geometry::write_gltf(odd, g.pieces, {{"s2d_class", "vase"}});
    try {
        database::import_gltf_model(odd, std::nullopt, {});
        FAIL();
    } catch (const std::runtime_error& e) {
        EXPECT_NE(std::string(e.what()).find("odd.glb: part name 'lid' gives label 'lid', which is no vase label"), std::string::npos) << e.what();
    }
}

}  // namespace
}  // namespace s2d

#include "database/default_database.h"
#include "database/light_field.h"

namespace s2d {
namespace {

TEST(LightField, RepresentativeIsTheCentreNotTheOutlier) {
    database::GeneratorParams params;
    std::vector<database::Model> chairs;
    for (int i = 0; i < 5; ++i) chairs.push_back(database::analyse_generated(database::generate_model(ObjectClass::Chair, i, params), {}));
    // An outlier filed as a chair: an airplane.
    chairs.push_back(database::analyse_generated(database::generate_model(ObjectClass::Airplane, 0, params), {}));
    chairs.back().object_class = ObjectClass::Chair;
    std::vector<database::LightField> fields;
    for (const auto& m : chairs) fields.push_back(database::light_field(m));
    ASSERT_EQ(fields[0].views.size(), 10u);
    ASSERT_EQ(fields[0].views[0].size(), 45u);
    EXPECT_EQ(database::light_field_distance(fields[0], fields[0]), 0.0f);
    // Every chair is nearer to another chair than to the airplane.
    for (size_t i = 0; i < 5; ++i) {
        float nearest_chair = 1e30f;
        for (size_t j = 0; j < 5; ++j)
            if (j != i) nearest_chair = std::min(nearest_chair, database::light_field_distance(fields[i], fields[j]));
        EXPECT_LT(nearest_chair, database::light_field_distance(fields[i], fields[5])) << i;
    }
    auto reps = database::representatives(chairs, fields);
    ASSERT_EQ(reps.size(), 1u);
    EXPECT_LT(reps.at(ObjectClass::Chair), 5u);
}

}  // namespace
}  // namespace s2d
