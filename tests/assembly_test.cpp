// Part assembly on generated models, where the truth is known: fit to a sketch, rule R1 (a
// part against its own source neighbour lands where it was; against a scaled neighbour it
// keeps its insertion ratios), R2, R3 (the counterpart is the exact mirror image), snapping
// (contacts end on the neighbour, rigidity bounded, no NaN, no faces turned over) and
// removal.
#include <cmath>

#include <gtest/gtest.h>

#include "database/default_database.h"
#include "engine/assembly/assemble.h"
#include "engine/assembly/placement.h"
#include "engine/assembly/snapping.h"
#include "engine/geometry/primitives.h"

namespace s2d {
namespace {

using assembly::Box;
using assembly::SourcePart;

const database::Database& db() {
    static database::Database d = [] {
        database::GeneratorParams g;
        g.count = 40;
        return database::build_default_database(g);
    }();
    return d;
}

// A chair with the labels asked for (and, if `armrests`, a mirrored pair of armrests) whose
// back stands on its seat: its box starts above the middle of the seat's. (A back reaching down
// past the seat, as a club chair's does, nests the seat's height in its own, and R1 then keeps
// the nesting, not the ratios the test checks.)
uint32_t find_chair(bool armrests) {
    for (uint32_t m = 0; m < db().models.size(); ++m) {
        const database::Model& model = db().models[m];
        if (model.object_class != database::ObjectClass::Chair) continue;
        bool has_arm = false;
        for (const database::Part& p : model.parts) has_arm |= p.label == "armrest" && p.counterpart >= 0;
        if (has_arm != armrests || model.parts_labelled("seat").empty() || model.parts_labelled("back").empty())
            continue;
        assembly::Box seat = assembly::box_of(model.parts[size_t(model.parts_labelled("seat")[0])].mesh);
        assembly::Box back = assembly::box_of(model.parts[size_t(model.parts_labelled("back")[0])].mesh);
        if (back.lo.y > seat.centre().y) return m;
    }
    ADD_FAILURE() << "no such chair";
    return 0;
}

SourcePart part_of(uint32_t model, const std::string& label) {
    return {model, uint32_t(db().models[model].parts_labelled(label).at(0))};
}

void expect_near(glm::vec3 a, glm::vec3 b, float tol, const char* what) {
    EXPECT_LT(glm::distance(a, b), tol) << what << ": (" << a.x << ", " << a.y << ", " << a.z << ") vs (" << b.x << ", "
                                        << b.y << ", " << b.z << ")";
}

TEST(Assembly, FitToOwnProjectionIsIdentity) {
    uint32_t m = find_chair(false);
    const geometry::Mesh& back = db().models[m].parts[part_of(m, "back").part].mesh;
    assembly::CanvasView canvas = assembly::canvas_view(30.0f, 20.0f);
    assembly::PartTransform t = assembly::fit_to_sketch(back, canvas, assembly::projected_rect(back, canvas));
    EXPECT_NEAR(t.scale.x, 1.0f, 1e-4f);
    expect_near(t.translation, glm::vec3(0.0f), 1e-4f, "translation");
    // Twice as large a sketch box, moved: the part doubles and follows it in the view plane.
    assembly::Rect r = assembly::projected_rect(back, canvas);
    glm::vec2 c = r.centre() + glm::vec2(0.1f, -0.05f);
    assembly::Rect big{c - r.size(), c + r.size()};
    t = assembly::fit_to_sketch(back, canvas, big);
    EXPECT_NEAR(t.scale.x, 2.0f, 1e-3f);
    assembly::Rect got = assembly::projected_rect(assembly::transformed(back, t), canvas);
    EXPECT_LT(glm::distance(got.centre(), big.centre()), 1e-4f);
    EXPECT_LT(glm::distance(got.size(), big.size()), 1e-4f);
}

TEST(Assembly, SketchRectMapsCanvasPixelsToThePlane) {
    assembly::CanvasView canvas = assembly::canvas_view(0.0f, 0.0f, 480);
    features::Sketch s;
    s.canvas_width = s.canvas_height = 480;
    s.strokes.push_back({{{240.0f, 240.0f}, {480.0f, 0.0f}}, {}});
    auto r = assembly::sketch_rect(s, canvas);
    ASSERT_TRUE(r);
    EXPECT_NEAR(r->lo.x, 0.0f, 1e-6f);
    EXPECT_NEAR(r->hi.x, canvas.half_extent, 1e-5f);
    EXPECT_NEAR(r->hi.y, canvas.half_extent, 1e-5f);  // canvas y grows down, the plane's up
    EXPECT_FALSE(assembly::sketch_rect(features::Sketch{}, canvas));
}

TEST(Assembly, R1PartAgainstItsOwnSourceNeighbourLandsWhereItWas) {
    for (bool arms : {false, true}) {
        uint32_t m = find_chair(arms);
        assembly::Design design;
        assembly::CanvasView canvas;
        assembly::AssemblyParams params;
        params.snapping = params.stitching = false;  // R1 alone
        assembly::add_part(design, db().models, part_of(m, "seat"), canvas, std::nullopt, params);
        for (const char* label : {"back", "legs"}) {
            size_t i = assembly::add_part(design, db().models, part_of(m, label), canvas, std::nullopt, params).at(0);
            const geometry::Mesh& source = db().models[m].parts[part_of(m, label).part].mesh;
            expect_near(assembly::box_of(design.parts[i].mesh).centre(), assembly::box_of(source).centre(), 1e-4f,
                        label);
        }
    }
}

TEST(Assembly, R1KeepsInsertionRatiosAgainstAScaledNeighbour) {
    uint32_t m = find_chair(false);
    const database::Model& model = db().models[m];
    assembly::Design design;
    assembly::PlacedPart seat;
    seat.source = part_of(m, "seat");
    seat.label = "seat";
    seat.transform = assembly::scaling_about(glm::vec3(0.0f), glm::vec3(1.5f, 0.8f, 1.3f))
                         .then(assembly::translation_by({0.1f, -0.05f, 0.02f}));
    seat.mesh = assembly::transformed(model.parts[seat.source.part].mesh, seat.transform);
    design.parts.push_back(seat);
    for (const char* label : {"back", "legs"}) {
        SourcePart p = part_of(m, label);
        const geometry::Mesh& mesh = model.parts[p.part].mesh;
        assembly::PartTransform fit = assembly::scaling_about(assembly::box_of(mesh).centre(), glm::vec3(1.2f));
        assembly::PartTransform placed = assembly::place_part(db().models, design, p, fit);
        assembly::InsertionRatios want =
            assembly::insertion_ratios(assembly::box_of(mesh), assembly::box_of(model.parts[seat.source.part].mesh));
        assembly::InsertionRatios got = assembly::insertion_ratios(
            assembly::transformed(assembly::box_of(mesh), placed), assembly::box_of(design.parts[0].mesh));
        for (int a = 0; a < 3; ++a) {
            EXPECT_EQ(got.relation[a], want.relation[a]) << label << " axis " << a;
            EXPECT_NEAR(got.value[a], want.value[a], 1e-3f) << label << " axis " << a;
        }
        EXPECT_NEAR(placed.scale.y, 1.2f, 1e-6f) << "placement moves, it does not resize";
    }
}

TEST(Assembly, R2AlignsTheMirrorPlanesOfSelfSymmetricNeighbours) {
    uint32_t m = find_chair(false);
    const database::Model& model = db().models[m];
    ASSERT_TRUE(model.symmetry.found);
    ASSERT_TRUE(model.parts[part_of(m, "seat").part].self_symmetric);
    ASSERT_TRUE(model.parts[part_of(m, "back").part].self_symmetric);
    assembly::Design design;
    assembly::PlacedPart seat;
    seat.source = part_of(m, "seat");
    seat.label = "seat";
    seat.transform = assembly::translation_by({0.2f, 0.0f, 0.0f});
    seat.mesh = assembly::transformed(model.parts[seat.source.part].mesh, seat.transform);
    design.parts.push_back(seat);
    assembly::PartTransform placed = assembly::place_part(db().models, design, part_of(m, "back"), {});
    geometry::Plane a = assembly::placed_plane(model, seat.transform), b = assembly::placed_plane(model, placed);
    EXPECT_NEAR(std::abs(glm::dot(a.normal, b.normal)), 1.0f, 1e-5f);
    EXPECT_NEAR(b.offset * glm::dot(a.normal, b.normal), a.offset, 1e-4f);
}

TEST(Assembly, R3PlacesTheExactMirrorImageOfTheCounterpart) {
    uint32_t m = find_chair(true);
    const database::Model& model = db().models[m];
    assembly::Design design;
    assembly::CanvasView canvas;
    assembly::add_part(design, db().models, part_of(m, "seat"), canvas, std::nullopt);
    std::vector<size_t> added = assembly::add_part(design, db().models, part_of(m, "armrest"), canvas, std::nullopt);
    ASSERT_EQ(added.size(), 2u) << "the armrest and its mirror image";
    const assembly::PlacedPart& arm = design.parts[added[0]];
    const assembly::PlacedPart& mirror = design.parts[added[1]];
    EXPECT_EQ(mirror.mirror_of, int(added[0]));
    EXPECT_EQ(mirror.source.part, uint32_t(model.parts[arm.source.part].counterpart));
    geometry::Plane plane = assembly::design_plane(design, db().models);
    ASSERT_EQ(mirror.mesh.positions.size(), arm.mesh.positions.size());
    for (size_t i = 0; i < arm.mesh.positions.size(); ++i)
        ASSERT_LT(glm::distance(plane.reflect(arm.mesh.positions[i]), mirror.mesh.positions[i]), 1e-5f)
            << "vertex " << i;
    // Faces keep facing outwards: the winding flips with the reflection.
    EXPECT_EQ(mirror.mesh.faces[0], glm::uvec3(arm.mesh.faces[0].x, arm.mesh.faces[0].z, arm.mesh.faces[0].y));
    // The mirror lands where the source model's other armrest is.
    const geometry::Mesh& other = model.parts[size_t(model.parts[arm.source.part].counterpart)].mesh;
    expect_near(assembly::box_of(mirror.mesh).centre(), assembly::box_of(other).centre(), 0.02f, "mirrored armrest");
    // Removing the armrest removes its mirror.
    assembly::remove_part(design, added[0]);
    EXPECT_EQ(design.parts.size(), 1u);
}

void expect_snapped(const assembly::PlacedPart& p, const std::string& what) {
    const assembly::AssemblyReport& r = p.report;
    EXPECT_GT(r.contacts_snapped, 0) << what;
    EXPECT_LT(r.max_contact_distance, 0.01f) << what << ": contacts must end on the neighbour (model diagonal 1)";
    EXPECT_LT(r.rigidity_error, 0.05f) << what;
    EXPECT_EQ(r.inverted_faces, 0) << what;
    for (const glm::vec3& v : p.mesh.positions)
        ASSERT_TRUE(std::isfinite(v.x) && std::isfinite(v.y) && std::isfinite(v.z)) << what;
}

TEST(Assembly, SnappingDragsContactsOntoNeighboursOfAnotherModel) {
    // Legs and a back from one chair on the seat of another: placement alone leaves gaps.
    uint32_t a = find_chair(false);
    uint32_t b = a;
    for (uint32_t m = a + 1; m < db().models.size(); ++m)
        if (db().models[m].object_class == database::ObjectClass::Chair &&
            !db().models[m].parts_labelled("legs").empty()) {
            b = m;
            break;
        }
    ASSERT_NE(a, b);
    assembly::Design design;
    assembly::CanvasView canvas;
    assembly::add_part(design, db().models, part_of(a, "seat"), canvas, std::nullopt);
    for (const char* label : {"legs", "back"}) {
        size_t i = assembly::add_part(design, db().models, part_of(b, label), canvas, std::nullopt).at(0);
        expect_snapped(design.parts[i], label);
    }
}

TEST(Assembly, ABackIsPlacedAndSnappedOnATableTopServingAsTheSeat) {
    // The studio's round back floated above a table top chosen as the seat, since
    // the back's seat neighbour was looked for by its exact label only.
    uint32_t chair = find_chair(false), table = 0;
    for (uint32_t m = 0; m < db().models.size(); ++m)
        if (db().models[m].object_class == database::ObjectClass::Table &&
            !db().models[m].parts_labelled("top").empty())
            table = m;
    ASSERT_EQ(db().models[table].object_class, database::ObjectClass::Table);
    assembly::Design design;
    assembly::CanvasView canvas;
    assembly::add_part(design, db().models, part_of(table, "top"), canvas, std::nullopt);
    size_t back = assembly::add_part(design, db().models, part_of(chair, "back"), canvas, std::nullopt).at(0);
    EXPECT_GT(design.parts[back].report.contacts_snapped, 0) << "the top is the back's seat neighbour";
    glm::vec3 lo(1e30f), hi(-1e30f);
    for (const assembly::PlacedPart& p : design.parts)
        for (const glm::vec3& v : p.mesh.positions) lo = glm::min(lo, v), hi = glm::max(hi, v);
    const float diagonal = glm::length(hi - lo);
    EXPECT_LT(assembly::mesh_gap(design.parts[back].mesh, design.parts[0].mesh, diagonal), 0.01f * diagonal);
}

TEST(Assembly, MeshGapIsTheLeastVertexToSurfaceDistance) {
    geometry::Mesh a = geometry::make_box({0.0f, 0.0f, 0.0f}, {1.0f, 1.0f, 1.0f}, 2);
    geometry::Mesh b = geometry::make_box({1.25f, 0.2f, 0.2f}, {2.0f, 0.8f, 0.8f}, 2);
    EXPECT_NEAR(assembly::mesh_gap(a, b, 10.0f), 0.25f, 1e-5f);
    EXPECT_NEAR(assembly::mesh_gap(b, a, 10.0f), 0.25f, 1e-5f);
    EXPECT_FLOAT_EQ(assembly::mesh_gap(a, b, 0.1f), 0.1f);  // farther than asked: capped
    geometry::Mesh touching = geometry::make_box({1.0f, 0.2f, 0.2f}, {2.0f, 0.8f, 0.8f}, 2);
    EXPECT_NEAR(assembly::mesh_gap(a, touching, 10.0f), 0.0f, 1e-6f);
}

TEST(Assembly, ShapeMatchingStretchesOnlyAsMuchAsTheContactsAsk) {
    geometry::Mesh bar = geometry::make_box({-0.5f, -0.05f, -0.05f}, {0.5f, 0.05f, 0.05f}, 12);
    // Pull the ends apart by 10%: the bar must reach both targets, and stay finite and unfolded.
    std::vector<assembly::SnapTarget> targets = {{{-0.5f, 0.0f, 0.0f}, {-0.55f, 0.0f, 0.0f}},
                                                 {{0.5f, 0.0f, 0.0f}, {0.55f, 0.0f, 0.0f}}};
    geometry::Mesh m = bar;
    assembly::SnapResult r = assembly::snap_by_shape_matching(m, targets);
    EXPECT_FALSE(r.rigid);
    for (size_t i = 0; i < targets.size(); ++i) EXPECT_LT(glm::distance(r.moved_points[i], targets[i].target), 0.01f);
    EXPECT_EQ(r.inverted_faces, 0);
    EXPECT_GT(r.edge_strain, 0.0f);
    EXPECT_LT(r.edge_strain, 0.2f);
    float lo = 1e9f, hi = -1e9f;
    for (const glm::vec3& v : m.positions) lo = std::min(lo, v.x), hi = std::max(hi, v.x);
    EXPECT_NEAR(hi - lo, 1.1f, 0.02f);
    // Targets that agree move the bar rigidly.
    m = bar;
    r = assembly::snap_by_shape_matching(m, {{{-0.5f, 0, 0}, {-0.4f, 0.1f, 0}}, {{0.5f, 0, 0}, {0.6f, 0.1f, 0}}});
    EXPECT_TRUE(r.rigid);
    EXPECT_EQ(r.rigidity_error, 0.0f);
    for (size_t i = 0; i < m.positions.size(); ++i)
        ASSERT_LT(glm::distance(m.positions[i], bar.positions[i] + glm::vec3(0.1f, 0.1f, 0)), 1e-5f);
}

TEST(Assembly, ClosestPointOnMesh) {
    geometry::Mesh box = geometry::make_box(glm::vec3(-1.0f), glm::vec3(1.0f), 3);
    expect_near(assembly::closest_point_on_mesh(box, {3.0f, 0.2f, -0.1f}), {1.0f, 0.2f, -0.1f}, 1e-5f, "face");
    expect_near(assembly::closest_point_on_mesh(box, {2.0f, 2.0f, 2.0f}), glm::vec3(1.0f), 1e-5f, "corner");
}

TEST(Assembly, SewsOpenBordersThatMeet) {
    // Two halves of an open cylinder, the upper one lifted a little: its lower rim closes onto the other's upper rim.
    geometry::Mesh lower = geometry::make_cylinder(0.2f, 0.3f, 24, 4, false);
    geometry::Mesh upper = lower;
    for (glm::vec3& v : upper.positions) v.y += 0.3f + 0.005f;
    int sewn = assembly::sew_open_borders(upper, lower, 0.02f);
    EXPECT_EQ(sewn, 24) << "the lower rim of the upper half";
    float lowest = 1e9f;
    for (const glm::vec3& v : upper.positions) lowest = std::min(lowest, v.y);
    geometry::Bounds b = geometry::bounds(lower);
    EXPECT_NEAR(lowest, b.max.y, 1e-6f);
}

}  // namespace
}  // namespace s2d
