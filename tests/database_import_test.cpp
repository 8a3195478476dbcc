// Importers on real Labeled PSB and COSEG files: part counts and labels as in the files, every
// face in exactly one part, orientation normalised, symmetric pairs, contacts; and bad input.
#include <fstream>
#include <set>

#include <gtest/gtest.h>

#include "database/import_labeled_off.h"
#include "database/sources.h"
#include "engine/geometry/mesh_io.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using testing::error_of;

using database::Model;

std::filesystem::path psb() { return *testing::datasets_dir() / "labeled-psb"; }

#define REQUIRE_DATASETS() \
    if (!testing::datasets_dir()) GTEST_SKIP() << "datasets not present"

glm::vec3 centroid(const database::Part& p) {
    glm::vec3 c(0.0f);
    for (const glm::vec3& v : p.mesh.positions) c += v;
    return c / float(p.mesh.positions.size());
}

glm::vec3 label_centroid(const Model& m, const std::string& label) {
    glm::vec3 c(0.0f);
    int n = 0;
    for (int i : m.parts_labelled(label)) {
        c += centroid(m.parts[size_t(i)]);
        ++n;
    }
    return n ? c / float(n) : c;
}

TEST(ImportPsb, ChairsHavePartsAsLabelledAndEveryFaceOnce) {
    REQUIRE_DATASETS();
    database::ImportOptions options;
    database::ImportReport report;
    std::vector<Model> chairs =
        database::import_source({.path = psb(), .categories = {"Chair"}, .limit = 4}, {}, options.analysis, &report)
            .models;
    ASSERT_EQ(chairs.size(), 4u);
    for (const Model& m : chairs) {
        geometry::Mesh source = geometry::read_off(m.source);
        std::vector<int> owner(source.faces.size(), -1);
        for (size_t p = 0; p < m.parts.size(); ++p)
            for (uint32_t f : m.parts[p].source_faces) {
                ASSERT_EQ(owner[f], -1) << m.name << ": face " << f << " in two parts";
                owner[f] = int(p);
            }
        EXPECT_EQ(std::count(owner.begin(), owner.end(), -1), 0) << m.name << ": faces in no part";
        std::set<std::string> labels;
        for (const auto& p : m.parts) labels.insert(p.label);
        EXPECT_TRUE(labels.count("seat") && labels.count("back") && labels.count("legs")) << m.name;
        // Orientation: legs below the seat, the back above it and behind it (+z is the front).
        glm::vec3 seat = label_centroid(m, "seat"), back = label_centroid(m, "back"), legs = label_centroid(m, "legs");
        EXPECT_LT(legs.y, seat.y) << m.name;
        EXPECT_GT(back.y, seat.y) << m.name;
        EXPECT_LT(back.z, seat.z) << m.name;
        // The legs are one part of several pieces.
        ASSERT_EQ(m.parts_labelled("legs").size(), 1u) << m.name;
        EXPECT_GE(m.parts[size_t(m.parts_labelled("legs")[0])].pieces.size(), 1u);
        // Touching parts have contacts: the seat touches the legs; the back touches something
        // (in these chairs the back panel rests on posts labelled "arm", not on the seat).
        int s = m.parts_labelled("seat")[0];
        std::vector<int> n = m.neighbours(s);
        EXPECT_TRUE(std::find(n.begin(), n.end(), m.parts_labelled("legs")[0]) != n.end()) << m.name;
        EXPECT_FALSE(m.neighbours(m.parts_labelled("back")[0]).empty()) << m.name;
        // And parts far apart have none: the back panel and the legs.
        std::vector<int> nb = m.neighbours(m.parts_labelled("back")[0]);
        EXPECT_TRUE(std::find(nb.begin(), nb.end(), m.parts_labelled("legs")[0]) == nb.end()) << m.name;
    }
}

TEST(ImportPsb, ArmrestsAndWingsAreSymmetricPairsAboutTheGlobalPlane) {
    REQUIRE_DATASETS();
    database::ImportOptions options;
    int chairs_with_pairs = 0, planes_found = 0, models = 0;
    for (const Model& m :
         database::import_source({.path = psb(), .categories = {"Chair", "Airplane"}, .limit = 5}, {}, options.analysis)
             .models) {
        ++models;
        planes_found += m.symmetry.found;
        if (!m.symmetry.found) continue;
        // The chairs and airplanes of the set are left-right symmetric: the plane is x = const.
        EXPECT_GT(std::abs(m.symmetry.plane.normal.x), 0.99f) << m.name;
        const std::string paired = m.object_class == database::ObjectClass::Chair ? "armrest" : "wings";
        std::vector<int> sides = m.parts_labelled(paired);
        if (sides.size() == 2) {
            ++chairs_with_pairs;
            EXPECT_EQ(m.parts[size_t(sides[0])].counterpart, sides[1]) << m.name;
            EXPECT_EQ(m.parts[size_t(sides[1])].counterpart, sides[0]) << m.name;
            // The two sides lie on opposite sides of the plane.
            float da = glm::dot(m.symmetry.plane.normal, centroid(m.parts[size_t(sides[0])])) - m.symmetry.plane.offset;
            float db = glm::dot(m.symmetry.plane.normal, centroid(m.parts[size_t(sides[1])])) - m.symmetry.plane.offset;
            EXPECT_LT(da * db, 0.0f) << m.name;
        }
        // A seat (or fuselage) is self-symmetric.
        const std::string middle = m.object_class == database::ObjectClass::Chair ? "seat" : "fuselage";
        EXPECT_TRUE(m.parts[size_t(m.parts_labelled(middle)[0])].self_symmetric) << m.name;
    }
    std::printf("%d models, %d with a global plane, %d with a split symmetric pair\n", models, planes_found,
                chairs_with_pairs);
    EXPECT_GE(planes_found, models * 7 / 10);
    EXPECT_GE(chairs_with_pairs, 3);
}

TEST(ImportPsb, AirplanesShareOneFrame) {
    REQUIRE_DATASETS();
    database::ImportOptions options;
    const std::vector<Model> planes =
        database::import_source({.path = psb(), .categories = {"Airplane"}, .limit = 6}, {}, options.analysis).models;
    ASSERT_EQ(planes.size(), 6u) << "the loop below checks something";
    for (const Model& m : planes) {
        glm::vec3 body = label_centroid(m, "fuselage");
        // The fuselage runs along z, the tail behind (toward -z) and the fin above.
        const database::Part& fuselage = m.parts[size_t(m.parts_labelled("fuselage")[0])];
        EXPECT_GT(std::abs(fuselage.obb.axes[0].z), 0.9f) << m.name << ": fuselage not along z";
        if (!m.parts_labelled("vertical_tail").empty()) {
            glm::vec3 fin = label_centroid(m, "vertical_tail");
            EXPECT_GT(fin.y, body.y) << m.name;
            EXPECT_LT(fin.z, body.z) << m.name;
        }
    }
}

TEST(ImportPsb, TablesAreUpright) {
    REQUIRE_DATASETS();
    database::ImportOptions options;
    const std::vector<Model> tables =
        database::import_source({.path = psb(), .categories = {"Table"}}, {}, options.analysis).models;
    ASSERT_GE(tables.size(), 10u) << "the loop below checks something";
    for (const Model& m : tables) {
        EXPECT_LT(label_centroid(m, "legs").y, label_centroid(m, "top").y) << m.name;
    }
}

TEST(ImportCoseg, ReadsSegFilesWithALabelMap) {
    REQUIRE_DATASETS();
    std::filesystem::path dir = *testing::datasets_dir() / "coseg-chairs-sample" / "Data";
    database::ImportOptions options;
    options.mapping.by_class[database::ObjectClass::Chair] = {{"1", "back"}, {"2", "seat"}, {"3", "legs"}};
    // (Shape 0 of the sample has no back label; shape 1 has all three.)
    geometry::Mesh mesh = geometry::read_off(dir / "shapes" / "1.off");
    std::vector<std::string> labels =
        database::read_coseg_labels(dir / "gt" / "1.seg", mesh.faces.size(), {{1, "1"}, {2, "2"}, {3, "3"}});
    Model m = database::import_labeled_mesh(dir / "shapes" / "1.off", labels, database::ObjectClass::Chair, "coseg/1",
                                            options);
    EXPECT_EQ(m.parts_labelled("seat").size(), 1u);
    EXPECT_EQ(m.parts_labelled("back").size(), 1u);
    EXPECT_LT(label_centroid(m, "legs").y, label_centroid(m, "seat").y);
    EXPECT_GT(label_centroid(m, "back").y, label_centroid(m, "seat").y);
    EXPECT_THROW(
        database::read_coseg_labels(dir / "gt" / "1.seg", mesh.faces.size() + 5, {{1, "1"}, {2, "2"}, {3, "3"}}),
        geometry::MeshError);
}

std::filesystem::path write(const std::string& name, const std::string& text) {
    std::filesystem::path p = testing::scratch_dir() / name;
    std::ofstream(p) << text;
    return p;
}

TEST(ImportPsb, BadLabelFilesGiveClearErrors) {
    std::string e = error_of([&] { database::read_psb_labels(write("a_labels.txt", "seat\n1 2 3 99 \n"), 10); });
    EXPECT_NE(
        e.find(
            "a_labels.txt:2: face 99 does not exist (the mesh has 10 faces): is this the labels file of another mesh?"),
        std::string::npos)
        << e;
    e = error_of([&] { database::read_psb_labels(write("b_labels.txt", "seat\n1 2\nback\n2 3\n"), 3); });
    EXPECT_NE(e.find("b_labels.txt:4: face 2 is labelled 'seat' on line 2 and 'back' here"), std::string::npos) << e;
    e = error_of([&] { database::read_psb_labels(write("c_labels.txt", "seat\n1 2\n"), 4); });
    EXPECT_NE(e.find("c_labels.txt: 2 of 4 faces have no label (the first is face 3)"), std::string::npos) << e;
    e = error_of([&] { database::read_psb_labels(write("d_labels.txt", "seat\n1 x\n"), 4); });
    EXPECT_NE(e.find("d_labels.txt:2: expected a face index, found 'x'"), std::string::npos) << e;

    // A label without a mapping names the label and the file.
    std::filesystem::path off =
        write("tetra.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
    e = error_of([&] {
        database::import_labeled_mesh(off, {"support", "support", "cushion", "support"}, database::ObjectClass::Chair,
                                      "t", {});
    });
    EXPECT_NE(e.find("tetra.off: label 'cushion' has no mapping to a chair label"), std::string::npos) << e;
    e = error_of([&] { database::read_label_mapping(write("map.json", R"({"chair": {"support": "cushion"}})")); });
    EXPECT_NE(e.find("map.json: chair.support maps to 'cushion', which is no chair label"), std::string::npos) << e;
}

}  // namespace
}  // namespace s2d
