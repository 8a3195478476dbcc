// The procedural default collection: deterministic, varied, styled, and its relations (symmetric
// pairs, contacts) found by the same analysis that real data goes through, where the truth is
// known by construction. Also the glTF files it is written as.
#include <cmath>
#include <fstream>
#include <map>
#include <set>

#include <gtest/gtest.h>

#include "database/generator.h"
#include "database/import_gltf.h"
#include "database/part_cutting.h"
#include "engine/geometry/gltf_io.h"
#include "engine/geometry/point_index.h"
#include "tests/support/test_meshes.h"

namespace s2d {
namespace {

using database::GeneratedModel;
using database::ObjectClass;

TEST(Generator, IsDeterministicAndEveryPartIsWatertight) {
    database::GeneratorParams params;
    params.count = 60;
    std::vector<GeneratedModel> a = database::generate_collection(params), b = database::generate_collection(params);
    ASSERT_EQ(a.size(), 60u);
    std::set<ObjectClass> classes;
    for (size_t i = 0; i < a.size(); ++i) {
        classes.insert(a[i].object_class);
        ASSERT_EQ(a[i].pieces.size(), b[i].pieces.size());
        for (size_t k = 0; k < a[i].pieces.size(); ++k)
            EXPECT_EQ(a[i].pieces[k].mesh.positions, b[i].pieces[k].mesh.positions);
        EXPECT_EQ(a[i].style, b[i].style);
    }
    EXPECT_EQ(classes.size(), 6u);
    params.seed = 2;
    EXPECT_NE(database::generate_collection(params)[0].pieces[0].mesh.positions, a[0].pieces[0].mesh.positions);
}

// Over the whole default collection: every piece closed, wound outward, finite, within the
// triangle budget (200 to 12,000 a piece, 40,000 a model); every model mirror-symmetric about
// x = 0.
TEST(Generator, EveryPieceIsClosedOutwardAndWithinItsBudget) {
    for (const GeneratedModel& g : database::generate_collection({})) {
        size_t model_faces = 0;
        for (const auto& p : g.pieces) {
            model_faces += p.mesh.faces.size();
            bool finite = true;
            for (glm::vec3 v : p.mesh.positions)
                finite = finite && std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z);
            ASSERT_TRUE(finite) << g.name << " " << p.name;
            EXPECT_TRUE(geometry::is_closed(p.mesh))
                << g.name << " " << p.name << " has " << geometry::boundary_edges(p.mesh).size() << " open edges";
            EXPECT_GT(geometry::signed_volume(p.mesh), 0.0) << g.name << " " << p.name << " is wound inward";
            EXPECT_GE(p.mesh.faces.size(), 200u) << g.name << " " << p.name;
            EXPECT_LE(p.mesh.faces.size(), 12000u) << g.name << " " << p.name;
        }
        EXPECT_LE(model_faces, 40000u) << g.name;
        std::vector<glm::vec3> points;
        for (const auto& p : g.pieces) points.insert(points.end(), p.mesh.positions.begin(), p.mesh.positions.end());
        std::vector<glm::vec3> mirrored = points;
        for (glm::vec3& v : mirrored) v.x = -v.x;
        geometry::PointIndex index(points);
        float worst = 0.0f;
        for (glm::vec3 v : mirrored) {
            float d2 = 0.0f;
            index.nearest(v, &d2);
            worst = std::max(worst, std::sqrt(d2));
        }
        geometry::Bounds bb = geometry::bounds(geometry::Mesh{points, {}, {}, {}});
        // Within the tessellation's size: a lathed or swept piece's vertices need not mirror onto
        // vertices, its surface does.
        EXPECT_LT(worst, 5e-3f * glm::length(bb.extent())) << g.name << " is not mirror-symmetric about x = 0";
    }
}

// Real-world sizes (metres), the facts the shape programs cite.
TEST(Generator, ModelsHaveRealWorldDimensions) {
    for (const GeneratedModel& g : database::generate_collection({})) {
        geometry::Mesh all;
        std::map<std::string, geometry::Mesh> by_label;
        for (const auto& p : g.pieces) {
            geometry::append(all, p.mesh);
            geometry::append(by_label[database::label_of_node(p.name)], p.mesh);
        }
        geometry::Bounds b = geometry::bounds(all);
        std::string family = g.style["family"];
        // Sizes follow the part variants (a family's model may take another family's part).
        switch (g.object_class) {
            case ObjectClass::Chair: {
                float seat_top = geometry::bounds(by_label.at("seat")).max.y;
                bool low = g.style["legs"] == "bun";  // a club chair's seat on short feet
                EXPECT_GT(seat_top, low ? 0.15f : 0.4f) << g.name;
                EXPECT_LT(seat_top, family == "stool" ? 0.8f : 0.56f) << g.name;
                EXPECT_NEAR(b.min.y, 0.0f, 0.005f) << g.name << " does not stand on the floor";
                if (by_label.count("back") && !low) {
                    EXPECT_GT(b.max.y, 0.7f) << g.name;
                    EXPECT_LT(b.max.y, 1.2f) << g.name;
                }
                break;
            }
            case ObjectClass::Table: {
                float top = geometry::bounds(by_label.at("top")).max.y;
                EXPECT_NEAR(b.min.y, 0.0f, 0.005f) << g.name << " does not stand on the floor";
                if (family == "coffee") {
                    EXPECT_NEAR(top, 0.42f, 0.05f) << g.name;
                } else {
                    EXPECT_NEAR(top, 0.74f, 0.03f) << g.name;
                }
                EXPECT_GT(b.extent().x, 0.6f) << g.name;
                EXPECT_LT(b.extent().x, 2.3f) << g.name;
                break;
            }
            case ObjectClass::Airplane: {
                // Span against length: about 1 for airliners and jets, 0.6-0.7 for fighters,
                // over 2 for gliders.
                float ratio = b.extent().x / b.extent().z;
                if (family == "glider" && g.style["wings"] == "glider") {
                    EXPECT_GT(ratio, 1.7f) << g.name;
                } else if (family == "fighter" && g.style["wings"] == "delta") {
                    EXPECT_LT(ratio, 0.9f) << g.name;
                } else if (g.style["wings"] == "swept" || g.style["wings"] == "straight") {
                    EXPECT_NEAR(ratio, 0.95f, 0.3f) << g.name;
                }
                if (g.style["fuselage"] == "airliner") {
                    EXPECT_GT(b.extent().z, 29.0f) << g.name;
                }
                if (g.style["fuselage"] == "glider") {
                    EXPECT_LT(b.extent().z, 9.0f) << g.name;
                }
                break;
            }
            case ObjectClass::Bird: {
                // Wingspan as field guides give it, tip to tip along the wings, whatever the point
                // of the beat: twice the farthest wing point from the body's axis.
                float length = b.extent().z, reach = 0.0f;
                for (glm::vec3 p : by_label.at("wings").positions) reach = std::max(reach, std::hypot(p.x, p.y));
                EXPECT_GT(2.0f * reach, 1.2f * length) << g.name << " wings are not spread";
                if (family == "songbird") {
                    EXPECT_LT(length, 0.4f) << g.name;
                }
                break;
            }
            case ObjectClass::Vase:
                EXPECT_NEAR(b.min.y, 0.0f, 0.005f) << g.name;
                EXPECT_GT(b.extent().y, 0.05f) << g.name;
                EXPECT_LT(b.extent().y, 0.95f) << g.name;
                break;
            case ObjectClass::Lamp:
                if (g.style["pole"] == "straight" || g.style["pole"] == "arched") {
                    EXPECT_GT(b.extent().y, 1.3f) << g.name;
                }
                if (g.style["pole"] == "stem" || g.style["pole"] == "articulated") {
                    EXPECT_LT(b.extent().y, 1.0f) << g.name;
                }
                break;
        }
    }
}

TEST(Generator, EveryFamilyIsReachedAndModelsMostlyFollowTheirFamily) {
    const std::map<ObjectClass, std::set<std::string>> families = {
        {ObjectClass::Chair, {"windsor", "ladder-back", "dining", "office", "cantilever", "club", "stool"}},
        {ObjectClass::Table, {"dining", "farmhouse", "pedestal", "trestle", "coffee", "desk"}},
        {ObjectClass::Airplane, {"airliner", "turboprop", "bizjet", "fighter", "glider"}},
        {ObjectClass::Bird, {"songbird", "raptor", "seabird", "waterfowl"}},
        {ObjectClass::Vase, {"amphora", "bottle", "jug", "bowl", "cylinder"}},
        {ObjectClass::Lamp, {"floor", "arc", "desk", "table"}}};
    std::map<ObjectClass, std::set<std::string>> seen;
    // family -> key -> variant -> count
    std::map<std::string, std::map<std::string, std::map<std::string, int>>> variants;
    std::map<ObjectClass, std::map<std::string, std::set<std::string>>> per_key;
    for (const GeneratedModel& g : database::generate_collection({})) {
        std::string family = g.style["family"];
        seen[g.object_class].insert(family);
        for (const auto& [key, value] : g.style.items()) {
            if (key == "family" || !value.is_string()) continue;
            variants[std::string(database::class_name(g.object_class)) + "/" + family][key][value]++;
            per_key[g.object_class][key].insert(value);
        }
        // Each piece records its label's variant.
        for (const auto& p : g.pieces) {
            std::string label = database::label_of_node(p.name), key = label.ends_with("_tail") ? "tail" : label;
            EXPECT_EQ(p.extras["variant"], g.style[key]) << g.name << " " << p.name;
        }
    }
    for (const auto& [c, names] : families) EXPECT_EQ(seen[c], names) << database::class_name(c);
    // Parts vary: chairs alone have several seats, backs and legs.
    EXPECT_GE(per_key[ObjectClass::Chair]["seat"].size(), 6u);
    EXPECT_GE(per_key[ObjectClass::Chair]["back"].size(), 6u);
    EXPECT_GE(per_key[ObjectClass::Chair]["legs"].size(), 6u);
    // Within a family, each part's commonest variant is taken by most models (coherence 0.85,
    // plus agreement by chance), and never by all of them across the collection.
    int keys = 0, mixed = 0;
    for (const auto& [family, by_key] : variants)
        for (const auto& [key, counts] : by_key) {
            int total = 0, top = 0;
            for (const auto& [v, n] : counts) total += n, top = std::max(top, n);
            if (total < 8) continue;
            ++keys;
            mixed += top < total;
            EXPECT_GE(top, total * 55 / 100) << family << " " << key;
        }
    EXPECT_GT(mixed, keys / 2) << "families never mix";
}

TEST(Generator, AnalysisFindsTheKnownRelations) {
    database::GeneratorParams params;
    params.count = 60;
    std::filesystem::path dir = testing::scratch_dir() / "generated";
    std::filesystem::create_directories(dir);
    int checked_pairs = 0;
    for (const GeneratedModel& g : database::generate_collection(params)) {
        std::filesystem::path file = dir / (g.name.substr(g.name.find('/') + 1) + ".glb");
        geometry::write_gltf(file, g.pieces,
                             {{"s2d_class", database::class_name(g.object_class)}, {"s2d_frame", "y-up z-front"}});
        database::Model m = database::import_gltf_model(file, std::nullopt, {});
        // Every generated model is built mirror-symmetric about x = 0.
        EXPECT_TRUE(m.symmetry.found) << m.name << " error " << m.symmetry.error;
        EXPECT_GT(std::abs(m.symmetry.plane.normal.x), 0.99f) << m.name;
        // Pieces named ".left"/".right" of a paired label become a symmetric pair of parts.
        std::map<std::string, int> sided;
        for (const auto& p : g.pieces)
            if (p.name.find(".left") != std::string::npos &&
                database::is_paired_label(g.object_class, database::label_of_node(p.name)))
                sided[database::label_of_node(p.name)]++;
        for (auto [label, n] : sided) {
            std::vector<int> parts = m.parts_labelled(label);
            ASSERT_EQ(parts.size(), 2u) << m.name << " " << label;
            EXPECT_EQ(m.parts[size_t(parts[0])].counterpart, parts[1]) << m.name << " " << label;
            ++checked_pairs;
        }
        // Parts built to touch have contacts; every part touches some other.
        for (size_t p = 0; p < m.parts.size(); ++p)
            EXPECT_FALSE(m.neighbours(int(p)).empty()) << m.name << " " << m.parts[p].label << " " << g.style.dump();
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
        EXPECT_NE(std::string(e.what()).find("odd.glb: part name 'lid' gives label 'lid', which is no vase label"),
                  std::string::npos)
            << e.what();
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
    for (int i = 0; i < 5; ++i)
        chairs.push_back(database::analyse_generated(database::generate_model(ObjectClass::Chair, i, params), {}));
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

#include "engine/contours/contour_mesh.h"

namespace s2d {
namespace {

// What the drawing stage reads of every part of a 150-model collection is finite: positions, normals, principal
// curvatures and directions, their derivatives, and the part's radius and feature size. (A
// degenerate facet of the modelling kit once gave a NaN normal, and the rasteriser turned the
// NaN into a pixel index.)
TEST(Generator, EveryPartsContourMeshIsFinite) {
    // 150 models reach every family of every class (seed 1) at half the cost: the curvature
    // pass is the slow part, 4 minutes for all 300 under ASan.
    database::GeneratorParams params;
    params.count = 150;
    const std::vector<GeneratedModel> all = database::generate_collection(params);
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(all.size()); ++i) {
        const GeneratedModel& g = all[size_t(i)];
        database::Model m = database::analyse_generated(g, {});
        for (const database::Part& part : m.parts) {
            contours::ContourMesh cm = contours::prepare_contour_mesh(part.mesh);
            size_t bad = 0, first = SIZE_MAX;
            for (size_t v = 0; v < cm.vertices.size(); ++v) {
                const gpu_layout::ContourVertex& x = cm.vertices[v];
                for (glm::vec4 q : {x.position_k1, x.normal_k2, x.dir1, x.dcurv})
                    if (!std::isfinite(q.x) || !std::isfinite(q.y) || !std::isfinite(q.z) || !std::isfinite(q.w)) {
                        ++bad;
                        first = std::min(first, v);
                    }
            }
            EXPECT_EQ(bad, 0u) << g.name << " " << part.label << ": " << bad << " non-finite values, first at vertex "
                               << first;
            EXPECT_TRUE(std::isfinite(cm.radius) && std::isfinite(cm.feature_size)) << g.name << " " << part.label;
        }
    }
}

}  // namespace
}  // namespace s2d
