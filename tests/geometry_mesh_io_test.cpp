// OFF and OBJ readers: good files, real files, and every kind of bad input with file and line.
#include <fstream>

#include <gtest/gtest.h>

#include "engine/geometry/mesh_io.h"
#include "engine/geometry/primitives.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using geometry::MeshError;

std::filesystem::path write_file(const std::string& name, const std::string& text) {
    std::filesystem::path p = testing::scratch_dir() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p;
}

// The error message of reading `text` as file `name`; "" when it reads fine.
std::string read_error(const std::string& name, const std::string& text) {
    try {
        geometry::read_mesh(write_file(name, text));
    } catch (const MeshError& e) {
        return e.what();
    }
    return "";
}

const char* kTetraOff = "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n";

TEST(MeshIo, ReadsOffWithCommentsAndPolygons) {
    auto mesh = geometry::read_mesh(
        write_file("quad.off", "OFF # header\n# a comment\n4 1 0\n0 0 0\n1 0 0\n1 1 0\n0 1 0\n4 0 1 2 3\n"));
    EXPECT_EQ(mesh.positions.size(), 4u);
    ASSERT_EQ(mesh.faces.size(), 2u);  // the quad as a fan of two triangles
    EXPECT_EQ(mesh.faces[1], glm::uvec3(0, 2, 3));
    auto tetra = geometry::read_mesh(write_file("tetra.off", kTetraOff));
    EXPECT_TRUE(geometry::is_closed(tetra));
}

TEST(MeshIo, ReadsObjWithGroupsSlashesAndRelativeIndices) {
    auto mesh = geometry::read_mesh(write_file("groups.obj",
                                               "v 0 0 0\nv 1 0 0\nv 0 1 0\nv 0 0 1\nvn 0 0 1\n"
                                               "g seat\nf 1//1 2//1 3//1\ng back\nf -4/1/1 -3 -1\n"));
    ASSERT_EQ(mesh.faces.size(), 2u);
    EXPECT_EQ(mesh.faces[1], glm::uvec3(0, 1, 3));
    ASSERT_EQ(mesh.group_names.size(), 2u);
    EXPECT_EQ(mesh.group_names[mesh.face_groups[0]], "seat");
    EXPECT_EQ(mesh.group_names[mesh.face_groups[1]], "back");
}

TEST(MeshIo, ObjRoundTrip) {
    geometry::Mesh torus = geometry::make_torus(1.0f, 0.3f, 12, 8);
    std::filesystem::path p = testing::scratch_dir() / "torus.obj";
    geometry::write_obj(p, torus);
    geometry::Mesh back = geometry::read_obj(p);
    ASSERT_EQ(back.positions.size(), torus.positions.size());
    ASSERT_EQ(back.faces, torus.faces);
    // Exactly: the writer gives each coordinate in the shortest form that reads back to it.
    for (size_t i = 0; i < back.positions.size(); ++i)
        EXPECT_EQ(back.positions[i], torus.positions[i]) << "vertex " << i;
}

TEST(MeshIo, ReadsRealLabeledPsbModels) {
    auto dir = testing::datasets_dir();
    if (!dir) GTEST_SKIP() << "datasets not present";
    for (auto [category, id] : {std::pair{"Chair", 101}, {"Airplane", 61}, {"Vase", 361}}) {
        std::filesystem::path p = *dir / "labeled-psb" / category / (std::to_string(id) + ".off");
        std::ifstream in(p);
        std::string header;
        size_t nv, nf;
        in >> header >> nv >> nf;
        geometry::Mesh mesh = geometry::read_off(p);
        EXPECT_EQ(mesh.positions.size(), nv) << p;
        EXPECT_EQ(mesh.faces.size(), nf) << p;
        EXPECT_GT(geometry::surface_area(mesh), 0.0);
    }
}

struct BadInput {
    const char* name;
    const char* text;
    const char* expected;  // substring of the message, which must also start with the file name
};

class MeshIoBadInput : public ::testing::TestWithParam<BadInput> {};

TEST_P(MeshIoBadInput, GivesClearErrorWithFileAndLine) {
    const BadInput& bad = GetParam();
    std::string message = read_error(bad.name, bad.text);
    ASSERT_FALSE(message.empty()) << bad.name << " was accepted";
    EXPECT_NE(message.find(bad.name), std::string::npos) << message;
    EXPECT_NE(message.find(bad.expected), std::string::npos) << message;
}

INSTANTIATE_TEST_SUITE_P(
    AllKinds, MeshIoBadInput,
    ::testing::Values(
        BadInput{"empty.off", "", "file is empty"}, BadInput{"blank.obj", "\n\n  \n", "file is empty"},
        BadInput{"no_header.off", "4 1 0\n0 0 0\n", "expected 'OFF' header"},
        BadInput{"short.off", "OFF\n10 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 2\n", ":2: header promises 10 vertices"},
        BadInput{"few_indices.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1\n",
                 ":6: face has 2 of its 3 vertex indices"},
        BadInput{"range.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 7\n", ":6: vertex index 7 out of range"},
        BadInput{"negative.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 -1 2\n", ":6: negative vertex index -1"},
        BadInput{"nan.off", "OFF\n3 1 0\n0 0 0\n1 nan 0\n0 1 0\n3 0 1 2\n", ":4: a vertex coordinate is not finite"},
        BadInput{"inf.obj", "v 0 0 0\nv 1 0 0\nv 0 inf 0\nf 1 2 3\n", ":3: a vertex coordinate is not finite"},
        BadInput{"token.off", "OFF\n3 1 0\n0 0 0\n1 x 0\n0 1 0\n3 0 1 2\n",
                 ":4: expected a number for a vertex coordinate, found 'x'"},
        BadInput{"count_token.off", "OFF\nthree 1 0\n", ":2: expected an integer for the vertex count"},
        BadInput{"degenerate.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n3 0 1 1\n",
                 ":6: degenerate face: vertex 1 repeats"},
        BadInput{"zero_area.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n", ":6: degenerate face: zero area"},
        BadInput{"two_vertex_face.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n0 1 0\n2 0 1\n",
                 ":6: a face needs at least 3 vertices"},
        BadInput{"range.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 4\n", ":4: vertex index 4 out of range"},
        BadInput{"relative.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf -1 -2 -4\n", ":4: vertex index -4 out of range"},
        BadInput{"zero_index.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 0 1 2\n", ":4: vertex index 0"},
        BadInput{"no_faces.obj", "v 0 0 0\nv 1 0 0\n", "mesh has no faces"},
        BadInput{"token.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 three\n", ":4: expected an integer for a vertex index"},
        BadInput{"format.ply", "ply\n", "unknown mesh format '.ply'"}),
    [](const ::testing::TestParamInfo<BadInput>& param_info) {
        std::string s = param_info.param.name;
        for (char& c : s)
            if (!std::isalnum(static_cast<unsigned char>(c))) c = '_';
        return s;
    });

TEST(MeshIo, DegenerateFacesCanBeDroppedWithWarnings) {
    geometry::MeshReadOptions options;
    options.allow_degenerate = true;
    geometry::MeshReadReport report;
    auto mesh = geometry::read_off(
        write_file("mixed.off", "OFF\n4 2 0\n0 0 0\n1 0 0\n0 1 0\n2 0 0\n3 0 1 2\n3 0 1 3\n"), options, &report);
    EXPECT_EQ(mesh.faces.size(), 1u);
    ASSERT_EQ(report.warnings.size(), 1u);
    EXPECT_NE(report.warnings[0].find("mixed.off:8: degenerate face: zero area (dropped)"), std::string::npos)
        << report.warnings[0];
    // All faces degenerate: the mesh has no area, which is an error even then.
    EXPECT_THROW(geometry::read_off(write_file("flat.off", "OFF\n3 1 0\n0 0 0\n1 0 0\n2 0 0\n3 0 1 2\n"), options),
                 MeshError);
}

TEST(MeshIo, MissingFileNamesThePath) {
    try {
        geometry::read_mesh("/nonexistent/chair.off");
        FAIL();
    } catch (const MeshError& e) {
        EXPECT_EQ(std::string(e.what()), "/nonexistent/chair.off: cannot open file");
    }
}

}  // namespace
}  // namespace s2d
