// Design sessions over a small generated database: every kind of step undone returns the exact
// earlier state and redone the exact later one; save, load, save gives identical bytes and the
// same state; damaged, truncated, newer and foreign files are refused, offering the autosave;
// bad steps are refused without changing anything; exports load back with the same parts.
#include <filesystem>
#include <fstream>

#include <gtest/gtest.h>

#include "database/default_database.h"
#include "engine/evaluation/accuracy.h"
#include "engine/evaluation/part_similarity.h"
#include "engine/evaluation/rebuild.h"
#include "engine/geometry/gltf_io.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/primitives.h"
#include "engine/io/atomic_file.h"
#include "engine/assembly/fit.h"
#include "engine/session/canvas_hits.h"
#include "engine/session/canvas_picture.h"
#include "engine/session/export.h"
#include "engine/session/gallery.h"
#include "engine/session/line_drawing.h"
#include "engine/session/script.h"
#include "tests/support/accuracy_checks.h"
#include "tests/support/small_views.h"

namespace s2d {
namespace {

using nlohmann::json;

const database::Database& db() {
    static database::Database d = testing::small_generated_database(24);
    return d;
}

const retrieval::RetrievalIndex& ix() {
    static retrieval::RetrievalIndex i(db());
    return i;
}

std::filesystem::path temp_dir() {
    std::filesystem::path d =
        std::filesystem::temp_directory_path() / ("s2d-session-test-" + std::to_string(::getpid()));
    std::filesystem::create_directories(d);
    return d;
}

// Everything a state holds, as bytes: equal digests mean equal states.
std::string digest(const session::SessionState& s) {
    json j = {{"class", s.has_class ? int(s.object_class) : -1},
              {"ref", s.reference_model},
              {"az", s.azimuth},
              {"el", s.elevation},
              {"label", s.label},
              {"l1", s.lambda1},
              {"l2", s.lambda2},
              {"top", s.top}};
    for (const auto& st : s.sketch.strokes) {
        json pts = json::array();
        for (glm::vec2 p : st.points) pts.push_back({p.x, p.y});
        j["strokes"].push_back({pts, st.pressure});
    }
    for (const auto& c : s.candidates) j["candidates"].push_back({c.part.model, c.part.part, c.score});
    for (const auto& p : s.suggestions) j["suggestions"].push_back({p.model, p.part});
    std::string out = j.dump();
    for (const auto& p : s.design.parts) {
        out += p.label + std::to_string(p.source.model) + ":" + std::to_string(p.source.part) + ":" +
               std::to_string(p.mirror_of);
        out.append(reinterpret_cast<const char*>(p.mesh.positions.data()), p.mesh.positions.size() * sizeof(glm::vec3));
        out.append(reinterpret_cast<const char*>(p.mesh.faces.data()), p.mesh.faces.size() * sizeof(glm::uvec3));
    }
    return out;
}

// Applies a step, checks that undo restores the state before it exactly and redo the state after.
void apply_undo_redo(session::Session& s, const json& step) {
    std::string before = digest(s.state());
    s.apply(step);
    std::string after = digest(s.state());
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(digest(s.state()), before) << "undo of " << step.dump().substr(0, 80);
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(digest(s.state()), after) << "redo of " << step.dump().substr(0, 80);
}

std::vector<json> traced_strokes(const session::Session& s, const std::string& label) {
    const database::Model& ref = db().models[s.state().reference_model];
    geometry::Mesh mesh;
    for (int p : ref.parts_labelled(label)) geometry::append(mesh, ref.parts[size_t(p)].mesh);
    features::Sketch sk = session::trace_strokes(session::canvas_line_drawing(mesh, session::canvas_of(s.state())));
    std::vector<json> out;
    for (const auto& st : sk.strokes) {
        json pts = json::array();
        for (glm::vec2 p : st.points) pts.push_back({p.x, p.y});
        out.push_back({{"op", "stroke"}, {"points", pts}});
    }
    return out;
}

// A chair with seat, back and a suggestion, touching every kind of step.
session::Session chair_session(session::SessionOptions options = {}) {
    session::Session s(ix(), options);
    apply_undo_redo(s, {{"op", "class"}, {"class", "chair"}});
    apply_undo_redo(s, {{"op", "view"}, {"azimuth", 30}, {"elevation", 20}});
    apply_undo_redo(s, {{"op", "label"}, {"label", "seat"}});
    for (const json& st : traced_strokes(s, "seat")) apply_undo_redo(s, st);
    apply_undo_redo(s, {{"op", "lambda"}, {"lambda1", 0.3}, {"lambda2", 0.7}});
    apply_undo_redo(s, {{"op", "top"}, {"top", 12}});
    EXPECT_FALSE(s.state().candidates.empty());
    apply_undo_redo(s, {{"op", "choose"}, {"rank", 0}});
    apply_undo_redo(s, {{"op", "label"}, {"label", "back"}});
    std::vector<json> back = traced_strokes(s, "back");
    for (const json& st : back) apply_undo_redo(s, st);
    apply_undo_redo(s, {{"op", "stroke"}, {"points", {{10, 10}, {20, 25}}}, {"pressure", {0.2, 0.9}}});
    apply_undo_redo(s, {{"op", "erase_stroke"}, {"index", back.size()}});
    apply_undo_redo(s, {{"op", "choose"}, {"rank", 1}});
    EXPECT_FALSE(s.state().suggestions.empty());
    apply_undo_redo(s, {{"op", "suggestion"}, {"index", 0}});
    apply_undo_redo(s, {{"op", "clear_sketch"}});
    return s;
}

TEST(Session, EveryStepUndoesAndRedoesExactly) {
    session::Session s = chair_session();
    EXPECT_GE(s.state().design.parts.size(), 3u);
    apply_undo_redo(s, {{"op", "remove"}, {"index", 1}});
    // Undo all the way back to the empty session, and forward again.
    std::string last = digest(s.state());
    size_t n = s.steps().size();
    while (s.undo()) {}
    EXPECT_EQ(s.cursor(), 0u);
    EXPECT_FALSE(s.state().has_class);
    while (s.redo()) {}
    EXPECT_EQ(s.cursor(), n);
    EXPECT_EQ(digest(s.state()), last);
    // A new step after an undo drops what could have been redone.
    s.undo();
    s.apply({{"op", "view"}, {"azimuth", 0}, {"elevation", 0}});
    EXPECT_FALSE(s.can_redo());
    EXPECT_EQ(s.steps().size(), n);
}

TEST(Session, SaveLoadSaveIsByteIdenticalAndRestoresTheState) {
    std::filesystem::path dir = temp_dir();
    session::Session s = chair_session();
    s.undo();  // the cursor is saved too
    s.save(dir / "a.json");
    session::Session loaded = session::Session::load(dir / "a.json", ix());
    loaded.save(dir / "b.json");
    EXPECT_EQ(io::read_file(dir / "a.json"), io::read_file(dir / "b.json"));
    EXPECT_EQ(digest(loaded.state()), digest(s.state()));
    EXPECT_EQ(loaded.cursor(), s.cursor());
    ASSERT_TRUE(loaded.redo());
    ASSERT_TRUE(s.redo());
    EXPECT_EQ(digest(loaded.state()), digest(s.state()));
}

TEST(Session, AutosavesAfterEveryChange) {
    std::filesystem::path dir = temp_dir();
    session::SessionOptions o;
    o.autosave = dir / "auto.json.autosave";
    session::Session s(ix(), o);
    s.apply({{"op", "class"}, {"class", "table"}});
    EXPECT_EQ(json::parse(io::read_file(o.autosave))["steps"].size(), 1u);
    s.apply({{"op", "view"}, {"azimuth", 10}, {"elevation", 5}});
    s.undo();
    json a = json::parse(io::read_file(o.autosave));
    EXPECT_EQ(a["steps"].size(), 2u);
    EXPECT_EQ(a["cursor"], 1);
}

// Refused when opened, and refused when run as a design script (one reader of session files),
// saying `script_why` then (default: `why`; none: a script is not checked, as for the database,
// which only opening knows).
void expect_refused(const std::filesystem::path& path, const std::string& why,
                    std::optional<std::string> script_why = std::string()) {
    if (script_why && script_why->empty()) script_why = why;
    for (int script = 0; script <= int(script_why.has_value()); ++script) {
        try {
            if (script)
                session::read_script(path);
            else
                session::Session::load(path, ix());
            ADD_FAILURE() << path << " was not refused" << (script ? " as a script" : "");
        } catch (const session::SessionError& e) {
            std::string msg = e.what();
            EXPECT_NE(msg.find(path.string()), std::string::npos) << msg;
            EXPECT_NE(msg.find(script ? *script_why : why), std::string::npos) << msg;
        }
    }
}

// The session file's text with its checksum made right again after an edit.
std::string resigned(json j) {
    j.erase("checksum");
    const std::string body = j.dump();
    char hex[17];
    std::snprintf(hex, sizeof hex, "%016llx",
                  static_cast<unsigned long long>(io::checksum(
                      std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(body.data()), body.size()))));
    j["checksum"] = hex;
    return j.dump();
}

TEST(Session, DamagedFilesAreRefusedAndTheAutosaveOffered) {
    std::filesystem::path dir = temp_dir();
    session::Session s = chair_session();
    std::string text = s.to_json_text();
    auto write = [&](const std::string& name, const std::string& body) {
        std::ofstream(dir / name, std::ios::binary) << body;
        return dir / name;
    };
    // A flipped digit inside the steps.
    std::string flipped = text;
    size_t at = flipped.find("\"azimuth\": 30");
    ASSERT_NE(at, std::string::npos);
    flipped[at + 11] = '4';
    expect_refused(write("flipped.json", flipped), "checksum mismatch");
    expect_refused(write("truncated.json", text.substr(0, text.size() / 2)), "damaged or truncated", "not valid JSON");
    json newer = json::parse(text);
    newer["version"] = session::kSessionFormatVersion + 1;
    expect_refused(write("newer.json", newer.dump()), "newer s2d");
    json foreign = json::parse(text);
    foreign["database"]["fingerprint"] = "0000000000000000";
    foreign.erase("checksum");
    foreign["checksum"] = "x";
    expect_refused(write("foreign.json", foreign.dump()), "checksum");
    expect_refused(write("notes.json", "{\"format\": \"something\"}"), "not an s2d session file",
                   "not a design script");
    json past = json::parse(text);
    past["cursor"] = past["steps"].size() + 1;
    expect_refused(write("past.json", resigned(past)), "its cursor is past its last step");
    json behind = json::parse(text);
    behind["cursor"] = 1;
    // A cursor within the steps: opened at it, and a script replays the rest and steps back.
    const std::filesystem::path behind_path = write("behind.json", resigned(behind));
    EXPECT_EQ(session::Session::load(behind_path, ix()).cursor(), 1u);
    const json script = session::read_script(behind_path);
    EXPECT_EQ(script.size(), 2 * s.steps().size() - 1);
    EXPECT_EQ(script.back(), json({{"op", "undo"}}));
    // With an autosave beside it, the refusal offers it.
    write("truncated.json.autosave", text);
    expect_refused(dir / "truncated.json",
                   "truncated.json.autosave (" + std::to_string(s.steps().size()) + " steps) can be opened instead",
                   "not valid JSON");
    EXPECT_NO_THROW(session::Session::load(dir / "truncated.json.autosave", ix()));
}

TEST(Session, SessionOfAnotherDatabaseIsRefused) {
    std::filesystem::path dir = temp_dir();
    session::Session s(ix());
    s.apply({{"op", "class"}, {"class", "chair"}});
    json j = json::parse(s.to_json_text());
    j["database"]["fingerprint"] = "0123456789abcdef";
    std::ofstream(dir / "other.json") << resigned(j);  // so only the fingerprint is wrong
    expect_refused(dir / "other.json", "made with another database", std::nullopt);
}

TEST(Session, BadStepsAreRefusedAndChangeNothing) {
    session::Session s(ix());
    auto refused = [&](const json& step, const std::string& why) {
        std::string before = digest(s.state());
        size_t n = s.steps().size();
        try {
            s.apply(step);
            ADD_FAILURE() << step.dump() << " was accepted";
        } catch (const session::SessionError& e) {
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        }
        EXPECT_EQ(digest(s.state()), before);
        EXPECT_EQ(s.steps().size(), n);
    };
    refused({{"op", "label"}, {"label", "seat"}}, "pick a class first");
    s.apply({{"op", "class"}, {"class", "chair"}});
    refused({{"op", "fly"}}, "unknown step 'fly'");
    refused({{"op", "class"}, {"class", "sofa"}}, "unknown class 'sofa'");
    refused({{"op", "label"}, {"label", "wings"}}, "'wings' is no chair label");
    refused({{"op", "view"}, {"azimuth", 0}, {"elevation", 120}}, "within -90..90");
    refused({{"op", "stroke"}, {"points", json::array()}}, "stroke: has no points");
    refused({{"op", "stroke"}, {"points", {{1, 2}, {"a", 3}}}}, "stroke: point 1: must be [x, y]");
    refused({{"op", "stroke"}, {"points", {{1, 2}, {1e7, 3}}}},
            "stroke: point 1: coordinate (10000000.000000, 3.000000) is absurdly far");
    refused({{"op", "stroke"}, {"points", {{1, 2}, {4, 3}}}, {"pressure", {0.5}}}, "one value per point");
    refused({{"op", "choose"}, {"rank", 0}}, "there is no candidate 0");
    refused({{"op", "suggestion"}, {"index", 2}}, "there is no suggestion 2");
    refused({{"op", "remove"}, {"index", 0}}, "the design has no part 0");
    refused({{"op", "choose"}, {"part", {{"model", "nowhere"}, {"part", 0}}}}, "no model named nowhere");
    refused({{"op", "lambda"}, {"lambda1", -1}, {"lambda2", 0}}, "must not be negative");
}

TEST(Session, ExportsLoadBackWithTheSameParts) {
    std::filesystem::path dir = temp_dir();
    session::Session s = chair_session();
    const assembly::Design& d = s.state().design;
    session::export_all(s, dir, "chair");
    for (const char* ext : {".glb", ".gltf"}) {
        geometry::GltfScene scene = geometry::read_gltf(dir / (std::string("chair") + ext));
        ASSERT_EQ(scene.nodes.size(), d.parts.size()) << ext;
        for (size_t i = 0; i < d.parts.size(); ++i) {
            EXPECT_EQ(scene.nodes[i].name, session::part_node_name(db(), d.parts[i]));
            EXPECT_EQ(scene.nodes[i].mesh.faces.size(), d.parts[i].mesh.faces.size());
            EXPECT_EQ(scene.nodes[i].extras["label"], d.parts[i].label);
            EXPECT_EQ(scene.nodes[i].extras["source_model"], db().models[d.parts[i].source.model].name);
        }
    }
    geometry::Mesh obj = geometry::read_obj(dir / "chair.obj");
    ASSERT_EQ(obj.group_names.size(), d.parts.size());
    size_t faces = 0;
    for (size_t i = 0; i < d.parts.size(); ++i) {
        EXPECT_EQ(obj.group_names[i], session::part_node_name(db(), d.parts[i]));
        faces += d.parts[i].mesh.faces.size();
    }
    EXPECT_EQ(obj.faces.size(), faces);
    for (const char* png : {"chair-shaded.png", "chair-lines.png"}) EXPECT_TRUE(std::filesystem::exists(dir / png));
}

// The mesh's drawn outline on the canvas spans its projection, within 3 pixels.
void expect_outline_is_projection(const geometry::Mesh& mesh, const assembly::CanvasView& canvas) {
    features::PixelBox lines = features::line_bounds(session::canvas_line_drawing(mesh, canvas));
    assembly::Rect truth = assembly::projected_rect(mesh, canvas);
    glm::vec2 lo = canvas.to_pixel({truth.lo.x, truth.hi.y}), hi = canvas.to_pixel({truth.hi.x, truth.lo.y});
    EXPECT_NEAR(float(lines.x0), lo.x, 3.0f);
    EXPECT_NEAR(float(lines.x1), hi.x, 3.0f);
    EXPECT_NEAR(float(lines.y0), lo.y, 3.0f);
    EXPECT_NEAR(float(lines.y1), hi.y, 3.0f);
}

TEST(Session, CanvasDrawingSharesTheCanvasFraming) {
    // A smooth sphere off centre: its drawn outline is its projection.
    geometry::Mesh sphere = geometry::make_icosphere(0.15f, 4);
    for (glm::vec3& v : sphere.positions) v += glm::vec3(0.1f, 0.2f, -0.05f);
    expect_outline_is_projection(sphere, assembly::canvas_view(30.0f, 20.0f, session::kCanvasSize));
}

TEST(Session, CreasedPartsAreOutlinedWhereTheyEnd) {
    // A box and a flat disc (sharp rims), from a three-quarter view above: the outline is the
    // projection, not a few pixels inside it (contour_mesh.h, crease silhouettes).
    assembly::CanvasView canvas = assembly::canvas_view(30.0f, 20.0f, session::kCanvasSize);
    expect_outline_is_projection(geometry::make_box({-0.2f, -0.05f, -0.15f}, {0.2f, 0.05f, 0.15f}, 4), canvas);
    expect_outline_is_projection(geometry::make_cylinder(0.2f, 0.04f, 48, 2, true), canvas);
}

TEST(Canvas, AStrokeOverAPartGuessesThatPartsLabel) {
    session::Session s(ix());
    s.apply({{"op", "class"}, {"class", "chair"}});
    const session::SessionState& st = s.state();
    const assembly::CanvasView canvas = session::canvas_of(st);
    int guessed = 0;
    for (const database::Part& p : db().models[st.reference_model].parts) {
        // A stroke along the inner third of the part's projected box, well inside it.
        const assembly::Rect r = assembly::projected_rect(p.mesh, canvas);
        const glm::vec2 a = canvas.to_pixel(glm::mix(r.lo, r.hi, glm::vec2(0.45f))),
                        b = canvas.to_pixel(glm::mix(r.lo, r.hi, glm::vec2(0.55f)));
        const std::string label = session::guess_label(db(), st, {a, b});
        // Parts overlap (a back over its legs); most strokes must land on their own part.
        guessed += label == p.label;
    }
    EXPECT_GE(guessed * 3, int(db().models[st.reference_model].parts.size()) * 2);
}

TEST(Canvas, TheEraserTakesTheNearestStrokeWithinReach) {
    features::Sketch sketch;
    sketch.strokes.push_back({{{10, 10}, {50, 10}}, {}});
    sketch.strokes.push_back({{{10, 40}, {50, 40}}, {}});
    EXPECT_EQ(session::nearest_stroke(sketch, {30, 14}, 12.0f), std::optional<size_t>(0));
    EXPECT_EQ(session::nearest_stroke(sketch, {48, 37}, 12.0f), std::optional<size_t>(1));
    EXPECT_EQ(session::nearest_stroke(sketch, {30, 25}, 12.0f), std::nullopt);  // 15 pixels from either
}

TEST(Canvas, StrokesAreInkedByTheLineImageRasteriser) {
    // The canvas's ink and a line image of the same radius set the same pixels.
    features::Sketch sketch;
    sketch.canvas_width = sketch.canvas_height = session::kCanvasSize;
    sketch.strokes.push_back({{{40.3f, 60.7f}, {200.1f, 90.2f}, {210.0f, 300.5f}}, {}});
    const features::LineImage lines = features::rasterize(sketch, {2.0f * session::kStrokeInkRadius});
    std::vector<uint8_t> rgba(size_t(session::kCanvasSize) * session::kCanvasSize * 4, 255);
    session::paint_stroke(rgba.data(), 4, sketch.strokes[0]);
    size_t inked = 0, differ = 0;
    for (int y = 0; y < session::kCanvasSize; ++y)
        for (int x = 0; x < session::kCanvasSize; ++x) {
            const bool ink = rgba[(size_t(y) * session::kCanvasSize + size_t(x)) * 4] == session::kStrokeInk[0];
            inked += ink;
            differ += ink != (lines.at(x, y) != 0);
        }
    EXPECT_GT(inked, 500u);
    EXPECT_EQ(differ, 0u);
}

TEST(Canvas, TheGalleryOffersCandidatesWhileThereAreAnyThenSuggestions) {
    session::Session s(ix());
    s.apply({{"op", "class"}, {"class", "chair"}});
    s.apply({{"op", "label"}, {"label", "seat"}});
    const features::Sketch traced = session::trace_strokes(session::canvas_line_drawing(
        db().models[s.state().reference_model].parts[0].mesh, session::canvas_of(s.state())));
    for (const features::Stroke& st : traced.strokes) {
        json pts = json::array();
        for (glm::vec2 p : st.points) pts.push_back({p.x, p.y});
        s.apply({{"op", "stroke"}, {"points", pts}});
    }
    session::Gallery g = session::gallery_of(db(), s.state(), 5);
    ASSERT_TRUE(g.candidates);
    ASSERT_EQ(g.entries.size(), std::min<size_t>(5, s.state().candidates.size()));
    for (size_t i = 0; i < g.entries.size(); ++i) {
        EXPECT_EQ(g.entries[i].ref, s.state().candidates[i].part);
        EXPECT_EQ(g.entries[i].score, s.state().candidates[i].score);
        EXPECT_EQ(g.entries[i].part, &db().models[g.entries[i].ref.model].parts[g.entries[i].ref.part]);
    }
    EXPECT_EQ(session::gallery_caption(g, 0).rfind("1  ", 0), 0u);
    const retrieval::PartRef first = g.entries[0].ref;
    s.apply(
        {{"op", "choose"}, {"rank", 0}, {"part", {{"model", db().models[first.model].name}, {"part", first.part}}}});
    g = session::gallery_of(db(), s.state(), 100);
    ASSERT_FALSE(g.candidates);
    ASSERT_EQ(g.entries.size(), s.state().suggestions.size());
    for (size_t i = 0; i < g.entries.size(); ++i) {
        EXPECT_EQ(g.entries[i].ref, s.state().suggestions[i]);
        EXPECT_FALSE(g.entries[i].score.has_value());
        EXPECT_NE(session::gallery_caption(g, i).find(g.entries[i].part->label), std::string::npos);
    }
}

TEST(Session, TracedStrokesFollowTheDrawing) {
    const database::Model& m = db().models[0];
    assembly::CanvasView canvas = assembly::canvas_view(30.0f, 20.0f, session::kCanvasSize);
    for (const database::Part& part : m.parts) {
        features::LineImage drawing = session::canvas_line_drawing(part.mesh, canvas);
        features::PixelBox lines = features::line_bounds(drawing);
        // Every piece traced (a person's sketch leaves short ones out; here none may be missed).
        session::TraceParams all;
        all.min_chain_px = 1;
        all.drop_fraction = 0.0f;
        features::Sketch sk = session::trace_strokes(drawing, all);
        ASSERT_FALSE(sk.strokes.empty()) << part.label;
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (const auto& st : sk.strokes)
            for (glm::vec2 p : st.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        EXPECT_NEAR(lo.x, float(lines.x0), 4.0f) << part.label;
        EXPECT_NEAR(hi.x, float(lines.x1), 4.0f) << part.label;
        EXPECT_NEAR(lo.y, float(lines.y0), 4.0f) << part.label;
        EXPECT_NEAR(hi.y, float(lines.y1), 4.0f) << part.label;
    }
}

TEST(Rebuild, CloseEnoughIsAGeometricTest) {
    const database::Model& m = db().models[0];
    evaluation::RebuildParams p;
    for (const database::Part& part : m.parts) EXPECT_TRUE(evaluation::close_enough(part, part, p)) << part.label;
    const database::Part& seat = m.parts[size_t(m.parts_labelled("seat").at(0))];
    const database::Part& legs = m.parts[size_t(m.parts_labelled("legs").at(0))];
    EXPECT_FALSE(evaluation::close_enough(legs, seat, p)) << "another label";
    database::Part thin = seat;
    thin.obb.half_extent.y *= 4.0f;  // same D2 (a copy), other proportions
    EXPECT_FALSE(evaluation::close_enough(thin, seat, p));
}

TEST(Rebuild, CloseEnoughAsksForTheTargetsStyleWhereItIsRecorded) {
    const database::Model& m = db().models[0];
    const database::Part& seat = m.parts[size_t(m.parts_labelled("seat").at(0))];
    evaluation::RebuildParams p;
    nlohmann::json round = {{"seat", "round"}}, square = {{"seat", "square"}};
    EXPECT_TRUE(evaluation::close_enough(seat, seat, p, &round, &round));
    EXPECT_FALSE(evaluation::close_enough(seat, seat, p, &square, &round)) << "the same geometry in another style";
    EXPECT_TRUE(evaluation::close_enough(seat, seat, p, nullptr, nullptr)) << "no styles: geometry alone";
    p.match_style = false;
    EXPECT_TRUE(evaluation::close_enough(seat, seat, p, &square, &round));
}

// On a collection without recorded styles the D2 tolerance is calibrated so that 10-30% of
// same-label pairs pass; with styles the fixed tolerance and the style test decide.
TEST(Rebuild, AcceptanceIsCalibratedWithoutStyles) {
    evaluation::RebuildParams p;
    database::Database plain = db();
    plain.meta.styles.clear();
    evaluation::Acceptance a = evaluation::calibrate_acceptance(plain, p);
    EXPECT_TRUE(a.calibrated);
    EXPECT_GT(a.pairs, 20u);
    EXPECT_GE(a.pass_fraction, 0.10) << "tolerance " << a.d2_tolerance;
    EXPECT_LE(a.pass_fraction, 0.30) << "tolerance " << a.d2_tolerance;
    evaluation::Acceptance styled = evaluation::calibrate_acceptance(db(), p);
    EXPECT_FALSE(styled.calibrated);
    EXPECT_EQ(styled.d2_tolerance, p.d2_tolerance);
    std::printf("without styles: D2 within %.3f passes %.0f%% of %zu pairs; with styles %.0f%%\n", a.d2_tolerance,
                100 * a.pass_fraction, a.pairs, 100 * styled.pass_fraction);
}

TEST(Rebuild, PairedDifferenceAndItsInterval) {
    std::vector<evaluation::DesignRun> without, with;
    for (int i = 0; i < 40; ++i) {
        without.push_back({0, i, 4, 4 + 3 + i % 3, 0});  // excess 3..5, mean 3.975
        with.push_back({0, i, 4, 4 + 1 + i % 3, 0});     // two fewer in every pair
    }
    evaluation::PairedDifference d = evaluation::paired_difference(without, with, 500, 1);
    EXPECT_DOUBLE_EQ(d.mean, -2.0);
    EXPECT_DOUBLE_EQ(d.low, -2.0);  // every pair differs by exactly 2: no spread
    EXPECT_DOUBLE_EQ(d.high, -2.0);
    EXPECT_NEAR(d.relative, -2.0 / 3.975, 1e-12);
    with[0].clicks += 40;  // one pair now goes the other way: the interval widens and covers it
    d = evaluation::paired_difference(without, with, 500, 1);
    EXPECT_DOUBLE_EQ(d.mean, -1.0);
    EXPECT_LT(d.low, d.mean);
    EXPECT_GT(d.high, d.mean);
}

TEST(Rebuild, HumanSketchesAreRougherThanTracesAndKeepTheOutline) {
    const database::Model& m = db().models[0];
    assembly::CanvasView canvas = assembly::canvas_view(30.0f, 20.0f, session::kCanvasSize);
    const database::Part& back = m.parts[size_t(m.parts_labelled("back").at(0))];
    evaluation::HumanSketchParams trace, rough;
    trace.level = 0.0f;
    features::Sketch a = evaluation::human_sketch(back.mesh, canvas, trace, 5);
    features::Sketch b = evaluation::human_sketch(back.mesh, canvas, rough, 5);
    features::Sketch c = evaluation::human_sketch(back.mesh, canvas, rough, 5);
    ASSERT_FALSE(a.strokes.empty());
    ASSERT_FALSE(b.strokes.empty());
    ASSERT_EQ(b.strokes.size(), c.strokes.size()) << "the same seed, the same sketch";
    for (size_t i = 0; i < b.strokes.size(); ++i) EXPECT_EQ(b.strokes[i].points, c.strokes[i].points) << "stroke " << i;
    // Another seed, another sketch.
    const features::Sketch d = evaluation::human_sketch(back.mesh, canvas, rough, 6);
    bool differs = d.strokes.size() != b.strokes.size();
    for (size_t i = 0; !differs && i < b.strokes.size(); ++i) differs = d.strokes[i].points != b.strokes[i].points;
    EXPECT_TRUE(differs) << "seed 6 drew seed 5's sketch";
    EXPECT_LE(b.strokes.size(), a.strokes.size()) << "fewer, longer strokes";
    // The rough sketch still spans the part: its box within 15% of the drawing's.
    auto box = [](const features::Sketch& s) {
        glm::vec2 lo(1e9f), hi(-1e9f);
        for (const auto& st : s.strokes)
            for (glm::vec2 p : st.points) lo = glm::min(lo, p), hi = glm::max(hi, p);
        return std::pair{lo, hi};
    };
    auto [alo, ahi] = box(a);
    auto [blo, bhi] = box(b);
    const float size = std::max(ahi.x - alo.x, ahi.y - alo.y);
    EXPECT_NEAR(blo.x, alo.x, 0.15f * size);
    EXPECT_NEAR(bhi.x, ahi.x, 0.15f * size);
    EXPECT_NEAR(blo.y, alo.y, 0.15f * size);
    EXPECT_NEAR(bhi.y, ahi.y, 0.15f * size);
    // The outline of a drawing is a part of its lines, and a closed box's inside is not in it.
    features::LineImage square(40, 40);
    for (int i = 5; i < 35; ++i)
        square.at(i, 5) = square.at(i, 34) = square.at(5, i) = square.at(34, i) = square.at(i, 20) = 255;
    features::LineImage outline = evaluation::outline_of(square);
    EXPECT_TRUE(outline.at(5, 20) && outline.at(20, 5) && outline.at(34, 30));
    EXPECT_FALSE(outline.at(20, 20)) << "the cross bar is interior";
}

TEST(Rebuild, SimulatedUserCountsClicksAndTimesEveryPart) {
    evaluation::RebuildParams p;
    p.designs_per_class = 1;
    p.trials = 2;
    evaluation::RebuildResult r = evaluation::evaluate_rebuilds(ix(), p);
    ASSERT_TRUE(r.runs.count(database::ObjectClass::Chair));
    for (const auto& [c, by_lambda] : r.runs) {
        EXPECT_EQ(by_lambda.size(), p.lambdas.size());
        for (const auto& [l, runs] : by_lambda) {
            ASSERT_EQ(runs.size(), 2u) << database::class_name(c);  // one design, two sketches
            for (size_t i = 0; i < runs.size(); ++i) {
                const evaluation::DesignRun& d = runs[i];
                // Paired: the same design and trial at the same place under every lambda.
                EXPECT_EQ(d.model, by_lambda.begin()->second[i].model);
                EXPECT_EQ(d.trial, int(i));
                // At least one look per part, at most `browse` candidates and the suggestions
                // (5 at most) looked at before sketching it.
                EXPECT_GE(d.clicks, d.parts) << database::class_name(c);
                EXPECT_LE(d.clicks, (int(p.browse) + 5) * d.parts) << database::class_name(c);
                EXPECT_LE(d.capped + d.suggested, d.parts);
            }
        }
    }
    for (const auto& [group, ms] : r.retrieval_ms) {
        EXPECT_EQ(int(ms.size()), r.group_parts.at(group));
        for (double t : ms) EXPECT_GT(t, 0.0);
    }
    // A user who never takes a suggestion sketches every part.
    evaluation::RebuildParams sketching = p;
    sketching.take_suggestions = false;
    sketching.lambdas = {p.lambdas.back()};
    for (const auto& [c, by_lambda] : evaluation::evaluate_rebuilds(ix(), sketching).runs)
        for (const evaluation::DesignRun& d : by_lambda.begin()->second)
            EXPECT_EQ(d.suggested, 0) << database::class_name(c);
    std::string clicks = evaluation::clicks_markdown(r, p), times = evaluation::timing_markdown(r, db());
    EXPECT_NE(clicks.find("| chair | 2 |"), std::string::npos) << clicks;
    EXPECT_NE(clicks.find("(95% CI)"), std::string::npos) << clicks;
    EXPECT_NE(times.find("chairs+tables"), std::string::npos) << times;
}

TEST(Accuracy, GeometricConsistentListsWithoutGeneratorStyles) {
    const database::Model& a = db().models[0];
    std::vector<std::string> labels;
    for (const database::Part& p : a.parts) labels.push_back(p.label);
    EXPECT_EQ(evaluation::model_shape_distance(a, a, labels), 0.0f);
    for (const database::Model& b : db().models) {
        if (b.object_class != a.object_class) {
            EXPECT_GT(evaluation::model_shape_distance(a, b, labels), 0.5f) << b.name;
        }
    }
    // The same experiment on a database that records no styles (as one built from real data).
    database::Database plain = db();
    plain.meta.styles.clear();
    ASSERT_FALSE(plain.meta.has_styles());
    retrieval::RetrievalIndex index(plain);
    evaluation::AccuracyParams p;
    p.scenarios_per_group = 3;
    p.lambdas = {{0.0, 0.0}, {0.5, 0.5}};
    testing::expect_accuracy_counts_scenarios(index, p);
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

// After every step of the six demos, every placed part touches another one (its
// nearest is within 1% of the design's diagonal); the worst case is printed.
TEST(Session, EveryPartOfTheDemosTouchesTheDesignAfterEveryStep) {
    float worst = 0.0f;
    std::string worst_at;
    for (const char* demo : {"chair", "table", "airplane", "vase", "lamp", "bird"}) {
        const std::filesystem::path file =
            std::filesystem::path(S2D_SOURCE_DIR) / "ui" / "demos" / ("demo-" + std::string(demo) + ".json");
        json steps = session::read_script(file);
        session::Session s(ix());
        session::ScriptOptions options;
        options.step_pictures = false;
        options.out_dir = temp_dir() / demo;
        std::filesystem::create_directories(options.out_dir);
        for (size_t k = 0; k < steps.size(); ++k) {
            try {
                session::run_script(s, json::array({steps[k]}), file.parent_path(), options);
            } catch (const std::exception& e) {
                FAIL() << demo << " step " << k + 1 << ": " << e.what();
            }
            const assembly::Design& d = s.state().design;
            if (d.parts.size() < 2) continue;
            for (size_t i = 0; i < d.parts.size(); ++i) {
                const float share = assembly::gap_to_design(d, i);
                std::string at = std::string(demo) + " step " + std::to_string(k + 1) + " (" +
                                 steps[k].value("op", "") + "), " + d.parts[i].label + " of " +
                                 db().models[d.parts[i].source.model].name;
                EXPECT_LT(share, 0.01f) << at << ": " << 100.0f * share
                                        << "% of the diagonal from the nearest other part";
                if (share > worst) worst = share, worst_at = at;
            }
        }
    }
    std::printf("worst gap over the six demos: %.3f%% of the design's diagonal (%s)\n", 100.0 * worst,
                worst_at.c_str());
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

// Replace in one action. The back is sketched again and another candidate replaces
// it where it was; one undo brings the old back (and the whole earlier state) back exactly.
TEST(Session, ReplaceSwapsAPartInOneStepAndOneUndoBringsItBack) {
    session::Session s = chair_session();
    auto index_of = [&](const std::string& label) {
        const auto& parts = s.state().design.parts;
        for (size_t i = 0; i < parts.size(); ++i)
            if (parts[i].label == label && parts[i].mirror_of < 0) return i;
        return parts.size();
    };
    const size_t back = index_of("back");
    ASSERT_LT(back, s.state().design.parts.size());
    const retrieval::PartRef old_back{s.state().design.parts[back].source.model,
                                      s.state().design.parts[back].source.part};
    s.apply({{"op", "label"}, {"label", "back"}});
    for (const json& st : traced_strokes(s, "back")) s.apply(st);
    size_t rank = 0;
    while (rank < s.state().candidates.size() && s.state().candidates[rank].part == old_back) ++rank;
    ASSERT_LT(rank, s.state().candidates.size()) << "no other back to replace it with";
    const retrieval::PartRef new_back = s.state().candidates[rank].part;
    const size_t parts = s.state().design.parts.size();
    apply_undo_redo(s,
                    {{"op", "replace"}, {"index", back}, {"rank", rank}});  // undo restores the state before, exactly
    const auto& d = s.state().design;
    EXPECT_EQ(d.parts.size(), parts);
    size_t backs = 0;
    for (size_t i = 0; i < d.parts.size(); ++i)
        if (d.parts[i].label == "back") {
            ++backs;
            EXPECT_EQ(d.parts[i].source.model, new_back.model);
            EXPECT_LT(assembly::gap_to_design(d, i), 0.01f) << "the new back is assembled in place";
        }
    EXPECT_EQ(backs, 1u);
    EXPECT_EQ(s.steps().back().value("op", ""), "replace");
    ASSERT_TRUE(s.undo());
    EXPECT_EQ(s.state().design.parts[back].source.model, old_back.model);
    // Bad indexes are refused and change nothing.
    EXPECT_THROW(s.apply({{"op", "replace"}, {"index", 99}, {"rank", 0}}), session::SessionError);
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

// Found by fuzz_design_script (169,679 executions in): a trace step's "seed" of 2.9e47 was
// converted to a 64-bit integer, which is undefined (UBSan). Numbers that are not whole or not
// in range are refused as the step's error; so are a script's version and a session's cursor.
TEST(Session, ScriptNumbersThatAreNotWholeAreRefused) {
    session::Session s(ix());
    session::ScriptOptions options;
    options.step_pictures = false;
    options.out_dir = temp_dir() / "bad-numbers";
    std::filesystem::create_directories(options.out_dir);
    const json steps = json::parse(R"([{"op": "class", "class": "chair"}, {"op": "label", "label": "seat"},
                                       {"op": "trace", "label": "seat", "seed": 2.88888888888888888e47}])");
    try {
        session::run_script(s, steps, temp_dir(), options);
        ADD_FAILURE() << "a seed of 2.9e47 was taken";
    } catch (const session::SessionError& e) {
        EXPECT_NE(std::string(e.what()).find("'seed' must be a non-negative whole number"), std::string::npos)
            << e.what();
    }
    const std::filesystem::path script = temp_dir() / "version.json", saved = temp_dir() / "cursor.json";
    io::write_file_atomically(script, std::string(R"({"format": "s2d-design-script", "version": 1e300, "steps": []})"));
    EXPECT_THROW(session::read_script(script), session::SessionError);
    io::write_file_atomically(saved,
                              std::string(R"({"format": "s2d-session", "version": 1, "cursor": -1e300, "steps": []})"));
    EXPECT_THROW(session::read_script(saved), session::SessionError);
}

}  // namespace
}  // namespace s2d
