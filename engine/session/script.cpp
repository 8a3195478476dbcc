#include "engine/session/script.h"

#include <cstdio>

#include "engine/assembly/assemble.h"
#include "engine/assembly/part_transform.h"
#include "engine/image/png.h"
#include "engine/io/json_file.h"
#include "engine/session/export.h"
#include "engine/session/line_drawing.h"
#include "engine/session/step_picture.h"

namespace s2d::session {
namespace {

using nlohmann::json;

std::string describe_state(const Session& s) {
    const SessionState& st = s.state();
    char buf[256];
    std::snprintf(buf, sizeof buf,
                  "%zu strokes, %zu candidates (retrieval %.1f ms), design %zu parts, %zu suggestions; session at step "
                  "%zu of %zu",
                  st.sketch.strokes.size(), st.candidates.size(), st.last_retrieval_ms, st.design.parts.size(),
                  st.suggestions.size(), s.cursor(), s.steps().size());
    return buf;
}

std::string describe_assembly(const Session& s) {
    const SessionState& st = s.state();
    if (st.design.parts.empty()) return "";
    // The part the user chose, not the mirror image R3 added after it.
    const assembly::PlacedPart& p = st.design.parts.back().mirror_of >= 0 && st.design.parts.size() > 1
                                        ? st.design.parts[st.design.parts.size() - 2]
                                        : st.design.parts.back();
    const assembly::AssemblyReport& r = p.report;
    const size_t index = size_t(&p - st.design.parts.data());
    char touch[96] = "";
    if (st.design.parts.size() > 1)
        std::snprintf(touch, sizeof touch, "; nearest other part %.2f%% of the design's diagonal away",
                      100.0 * assembly::gap_to_design(st.design, index));
    char buf[400];
    std::snprintf(
        buf, sizeof buf,
        "placed %s from %s: assembly %.2f ms (fit %.2f, placement %.2f, snapping %.2f, stitching %.2f); %d contacts, "
        "max gap %.4f, rigidity error %.4f%s",
        p.label.c_str(), s.db().models[p.source.model].name.c_str(), r.total_ms(), r.fit_ms, r.placement_ms,
        r.snapping_ms, r.stitching_ms, r.contacts_snapped, r.max_contact_distance, r.rigidity_error, touch);
    return buf;
}

// The strokes of a person over-sketching `mesh` (in the design space) from the state's view.
features::Sketch traced(const Session& s, const geometry::Mesh& mesh, const json& step) {
    assembly::CanvasView canvas = canvas_of(s.state());
    geometry::Mesh placed = mesh;
    float scale = step.value("scale", 1.0f);
    if (!(scale > 0.05f && scale < 20.0f)) throw SessionError("'scale' must be within 0.05..20");
    if (scale != 1.0f)
        placed =
            assembly::transformed(mesh, assembly::scaling_about(assembly::box_of(mesh).centre(), glm::vec3(scale)));
    TraceParams tp;
    if (step.contains("seed")) {
        // Read as what it is: a number past 2^64 (1e47) converted to an integer is undefined.
        if (!step["seed"].is_number_unsigned()) throw SessionError("'seed' must be a non-negative whole number");
        tp.seed = step["seed"].get<uint64_t>();
    }
    features::Sketch sketch = trace_strokes(canvas_line_drawing(placed, canvas), tp);
    glm::vec2 offset(0.0f);
    if (step.contains("offset")) {
        const json& o = step["offset"];
        if (!o.is_array() || o.size() != 2 || !o[0].is_number() || !o[1].is_number())
            throw SessionError("'offset' must be [dx, dy]");
        offset = {o[0].get<float>(), o[1].get<float>()};
    }
    for (features::Stroke& st : sketch.strokes)
        for (glm::vec2& p : st.points) p += offset;
    return sketch;
}

std::vector<json> expand(const Session& s, const json& step, const std::filesystem::path& base) {
    std::string op = step.value("op", "");
    features::Sketch sketch;
    if (op == "strokes") {
        if (!step.contains("file") || !step["file"].is_string()) throw SessionError("'strokes' needs a 'file'");
        std::filesystem::path file = base / step["file"].get<std::string>();
        try {
            sketch = features::read_sketch(file);
        } catch (const std::exception& e) {
            throw SessionError(e.what());
        }
        // Recorded on some canvas; the session's canvas is kCanvasSize square.
        float k = float(kCanvasSize) / float(std::max(1, std::max(sketch.canvas_width, sketch.canvas_height)));
        for (features::Stroke& st : sketch.strokes)
            for (glm::vec2& p : st.points) p *= k;
    } else {  // trace
        const SessionState& st = s.state();
        if (!st.has_class) throw SessionError("pick a class before tracing");
        std::string label = step.value("label", st.label);
        uint32_t model = st.reference_model;
        if (step.contains("model")) {
            std::string name = step["model"].get<std::string>();
            auto it = std::find_if(s.db().models.begin(), s.db().models.end(),
                                   [&](const database::Model& m) { return m.name == name; });
            if (it == s.db().models.end()) throw SessionError("no model named " + name);
            model = uint32_t(it - s.db().models.begin());
        }
        geometry::Mesh mesh;
        for (int p : s.db().models[model].parts_labelled(label))
            geometry::append(mesh, s.db().models[model].parts[size_t(p)].mesh);
        if (mesh.faces.empty())
            throw SessionError("model " + s.db().models[model].name + " has no part labelled '" + label + "'");
        sketch = traced(s, mesh, step);
        if (sketch.strokes.empty()) throw SessionError("tracing '" + label + "' gave no strokes from this view");
    }
    std::vector<json> steps;
    for (const features::Stroke& st : sketch.strokes) {
        json pts = json::array();
        for (glm::vec2 p : st.points) pts.push_back({p.x, p.y});
        json j = {{"op", "stroke"}, {"points", pts}};
        if (!st.pressure.empty()) j["pressure"] = st.pressure;
        steps.push_back(j);
    }
    return steps;
}

}  // namespace

json read_script(const std::filesystem::path& path) try {
    json j;
    try {
        j = io::read_json_file(path);
    } catch (const std::exception& e) {
        throw SessionError(e.what());
    }
    const std::string format = j.is_object() ? j.value("format", "") : "";
    // A session file is checked as Session::load checks it (the file is read once); the steps it left undone behind
    // its cursor are replayed, then stepped back.
    if (format == "s2d-session") {
        const SessionFile file = session_file_from_json(j, path);
        json steps = file.steps;
        for (size_t i = file.cursor; i < file.steps.size(); ++i) steps.push_back({{"op", "undo"}});
        return steps;
    }
    if (format != "s2d-design-script")
        throw SessionError(path.string() + ": not a design script (\"format\": \"s2d-design-script\") or session file");
    if (j.contains("version")) {
        if (!j["version"].is_number_integer())
            throw SessionError(path.string() + ": its \"version\" is not a whole number");
        const long long version = j["version"].get<long long>();
        if (version > 1)
            throw SessionError(path.string() + ": written for a newer s2d (script version " + std::to_string(version) +
                               ")");
    }
    if (!j.contains("steps") || !j["steps"].is_array()) throw SessionError(path.string() + ": has no \"steps\" array");
    return j["steps"];
} catch (const nlohmann::json::exception& e) {
    // A value of the wrong type where the checks above do not look (nlohmann's value() and
    // get() throw their own errors): refused like any other damage, naming the file.
    throw SessionError(path.string() + ": " + e.what());
}

void export_all(const Session& session, const std::filesystem::path& dir, const std::string& name,
                render::ShadedPainter& painter) {
    export_all(session.db(), session.state(), dir, name, painter);
}

void export_all(const database::Database& db, const SessionState& s, const std::filesystem::path& dir,
                const std::string& name, render::ShadedPainter& painter) {
    for (const char* ext : {".glb", ".gltf", ".obj"}) export_design(dir / (name + ext), db, s.design);
    // Shaded from the current view and three others, painted together; the line drawing from the current view.
    std::vector<render::ShadedPicture> views{design_picture(s.design, canvas_of(s))};
    for (auto [az, el] : {std::pair{0.0f, 0.0f}, {90.0f, 0.0f}, {215.0f, 30.0f}})
        views.push_back(design_picture(s.design, assembly::canvas_view(az, el, kCanvasSize)));
    image::write_png(dir / (name + "-shaded.png"), image::tile_row_major(painter.paint(views, kCanvasSize), 4, 2));
    image::write_png(dir / (name + "-lines.png"), render_design_lines(s.design, canvas_of(s)));
}

void run_script(Session& session, const json& steps, const std::filesystem::path& base_dir,
                const ScriptOptions& options) {
    render::ShadedPainter& painter = options.painter ? *options.painter : render::cpu_painter();
    if (options.step_pictures) std::filesystem::create_directories(options.out_dir / "steps");
    size_t picture = 0;
    auto picture_of = [&](const std::string& op, const std::string& caption) {
        if (!options.step_pictures) return;
        char name[64];
        std::snprintf(name, sizeof name, "%03zu-%s.png", picture++, op.c_str());
        image::write_png(options.out_dir / "steps" / name, render_step_picture(session, caption, painter));
    };
    for (size_t i = 0; i < steps.size(); ++i) {
        const json& step = steps[i];
        std::string op =
            step.is_object() && step.contains("op") && step["op"].is_string() ? step["op"].get<std::string>() : "";
        std::string where = "script step " + std::to_string(i + 1) + " (" + op + ")";
        try {
            if (op == "undo" || op == "redo") {
                bool ok = op == "undo" ? session.undo() : session.redo();
                if (!ok) throw SessionError(std::string("nothing to ") + op);
            } else if (op == "export") {
                std::string name = step.value("name", "design");
                if (name.empty() || name.find('/') != std::string::npos)
                    throw SessionError("'name' must be a plain file name");
                export_all(session, options.out_dir, name, painter);
                options.log(where + ": wrote " + (options.out_dir / name).string() + ".{glb,gltf,obj} and pictures");
                continue;
            } else if (op == "strokes" || op == "trace") {
                for (const json& stroke : expand(session, step, base_dir)) session.apply(stroke);
            } else {
                session.apply(step);
            }
        } catch (const SessionError& e) {
            throw SessionError(where + ": " + e.what());
        } catch (const nlohmann::json::exception& e) {
            // A field of the wrong type (found by fuzzing): the step is refused like any other.
            throw SessionError(where + ": " + e.what());
        }
        std::string line = where + ": " + describe_state(session);
        if ((op == "choose" || op == "suggestion")) line += "\n  " + describe_assembly(session);
        options.log(line);
        picture_of(op, std::to_string(i + 1) + ". " + op +
                           (session.state().has_class
                                ? std::string("  (") + database::class_name(session.state().object_class) + ")"
                                : ""));
    }
}

}  // namespace s2d::session
