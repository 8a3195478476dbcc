#include "engine/session/session.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/assembly/fit.h"
#include "engine/contours/view_sphere.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"
#include "engine/retrieval/suggestions.h"

namespace s2d::session {
namespace {

using nlohmann::json;

std::string hex64(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

uint64_t text_checksum(const std::string& text) {
    return io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

double number(const json& step, const char* key) {
    if (!step.contains(key) || !step[key].is_number()) throw SessionError(std::string("needs a number '") + key + "'");
    double v = step[key].get<double>();
    if (!std::isfinite(v)) throw SessionError(std::string("'") + key + "' must be finite");
    return v;
}

size_t count(const json& step, const char* key) {
    if (!step.contains(key) || !step[key].is_number_integer() || step[key].get<long long>() < 0)
        throw SessionError(std::string("needs a non-negative whole number '") + key + "'");
    return size_t(step[key].get<long long>());
}

std::string text(const json& step, const char* key) {
    if (!step.contains(key) || !step[key].is_string()) throw SessionError(std::string("needs a string '") + key + "'");
    return step[key].get<std::string>();
}

json part_json(const database::Database& db, retrieval::PartRef p) {
    const database::Model& m = db.models[p.model];
    return {{"model", m.name}, {"part", p.part}, {"label", m.parts[p.part].label}};
}

retrieval::PartRef part_from_json(const database::Database& db, const json& j) {
    if (!j.is_object()) throw SessionError("'part' must be an object {model, part}");
    std::string name = text(j, "model");
    size_t part = count(j, "part");
    for (uint32_t m = 0; m < db.models.size(); ++m)
        if (db.models[m].name == name) {
            if (part >= db.models[m].parts.size()) throw SessionError("model " + name + " has no part " + std::to_string(part));
            return {m, uint32_t(part)};
        }
    throw SessionError("no model named " + name + " in the database");
}

uint32_t reference_model(const database::Database& db, database::ObjectClass c) {
    std::string wanted = db.meta.representative(c).value_or("");
    int first = -1;
    for (uint32_t m = 0; m < db.models.size(); ++m) {
        if (db.models[m].object_class != c) continue;
        if (first < 0) first = int(m);
        if (db.models[m].name == wanted) return m;
    }
    if (first < 0) throw SessionError(std::string("the database has no ") + database::class_name(c) + " models");
    return uint32_t(first);
}

std::vector<std::string> design_labels(const SessionState& s) {
    std::vector<std::string> out;
    for (const assembly::PlacedPart& p : s.design.parts) out.push_back(p.label);
    return out;
}

}  // namespace

std::string database_fingerprint(const database::Database& db) {
    std::string all;
    for (const database::Model& m : db.models) {
        all += m.name;
        all += '\n';
        for (const database::Part& p : m.parts) all += p.label + ',';
        all += '\n';
    }
    return hex64(text_checksum(all));
}

assembly::CanvasView canvas_of(const SessionState& s) { return assembly::canvas_view(s.azimuth, s.elevation, kCanvasSize); }

std::vector<retrieval::PartRef> placed_parts(const SessionState& s) {
    std::vector<retrieval::PartRef> out;
    for (const assembly::PlacedPart& p : s.design.parts)
        if (p.mirror_of < 0) out.push_back({p.source.model, p.source.part});
    return out;
}

Session::Session(const retrieval::RetrievalIndex& index, SessionOptions options)
    : index_(&index), options_(std::move(options)), encoder_(std::make_unique<retrieval::SketchEncoder>(index)) {
    SessionState initial;
    initial.sketch.canvas_width = initial.sketch.canvas_height = kCanvasSize;
    states_.push_back(std::move(initial));
}

void Session::refresh_candidates(SessionState& s) const {
    s.candidates.clear();
    if (options_.defer_retrieval) {
        s.retrieval_pending = s.has_class && !s.label.empty() && !s.sketch.strokes.empty();
        return;
    }
    std::vector<retrieval::Candidate> c = compute_candidates(s, &s.last_retrieval_ms);
    s.candidates = std::move(c);
}

std::vector<retrieval::Candidate> Session::compute_candidates(const SessionState& s, double* ms) const {
    if (!s.has_class || s.label.empty() || s.sketch.strokes.empty()) return {};
    auto t0 = std::chrono::steady_clock::now();
    retrieval::Query q;
    q.object_class = s.object_class;
    q.label = s.label;
    q.sketch = encoder_->encode(s.sketch);
    contours::ViewSphere sphere(index_->views());
    q.view = sphere.nearest(canvas_of(s).frame.toward_camera);
    q.nearby_views = options_.nearby_views;
    q.placed = placed_parts(s);
    q.lambda1 = s.lambda1;
    q.lambda2 = s.lambda2;
    q.top = s.top;
    q.scoring = options_.scoring;
    std::vector<retrieval::Candidate> out;
    if (!q.sketch.empty()) out = retrieval::retrieve(*index_, q);
    if (ms) *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

bool Session::offer_candidates(uint64_t serial, std::vector<retrieval::Candidate> candidates, double ms) {
    SessionState& s = states_[cursor_];
    if (s.serial != serial || !s.retrieval_pending) return false;  // the state moved on: stale
    s.candidates = std::move(candidates);
    s.retrieval_pending = false;
    s.last_retrieval_ms = ms;
    return true;
}

SessionState Session::execute(const SessionState& before, json& step) const {
    const database::Database& d = db();
    SessionState s = before;
    s.serial = ++serial_;
    s.retrieval_pending = false;
    if (!step.is_object()) throw SessionError("a step must be a JSON object");
    std::string op = text(step, "op");
    json canonical = {{"op", op}};
    auto need_class = [&] {
        if (!s.has_class) throw SessionError("pick a class first (a \"class\" step)");
    };
    if (op == "class") {
        std::string name = text(step, "class");
        auto c = database::parse_class(name);
        if (!c) throw SessionError("unknown class '" + name + "'");
        SessionState fresh;
        fresh.has_class = true;
        fresh.object_class = *c;
        fresh.reference_model = reference_model(d, *c);
        fresh.azimuth = s.azimuth, fresh.elevation = s.elevation;
        fresh.lambda1 = s.lambda1, fresh.lambda2 = s.lambda2, fresh.top = s.top;
        fresh.sketch.canvas_width = fresh.sketch.canvas_height = kCanvasSize;
        fresh.design.object_class = *c;
        s = std::move(fresh);
        canonical["class"] = database::class_name(*c);
    } else if (op == "view") {
        float az = float(number(step, "azimuth")), el = float(number(step, "elevation"));
        if (el < -90.0f || el > 90.0f) throw SessionError("'elevation' must be within -90..90 degrees");
        s.azimuth = az, s.elevation = el;
        canonical["azimuth"] = az, canonical["elevation"] = el;
        refresh_candidates(s);
    } else if (op == "label") {
        need_class();
        std::string label = text(step, "label");
        const auto& labels = database::class_labels(s.object_class);
        if (std::find(labels.begin(), labels.end(), label) == labels.end())
            throw SessionError("'" + label + "' is no " + database::class_name(s.object_class) + " label");
        s.label = label;
        canonical["label"] = label;
        refresh_candidates(s);
    } else if (op == "stroke") {
        need_class();
        features::Stroke stroke;
        try {
            stroke = features::parse_stroke(step, features::kStrokeReachFactor * float(kCanvasSize));
        } catch (const features::SketchError& e) {
            throw SessionError(std::string("stroke: ") + e.what());
        }
        json pts = json::array();
        for (glm::vec2 v : stroke.points) pts.push_back({v.x, v.y});
        canonical["points"] = pts;
        if (!stroke.pressure.empty()) canonical["pressure"] = stroke.pressure;
        s.sketch.strokes.push_back(std::move(stroke));
        refresh_candidates(s);
    } else if (op == "erase_stroke") {
        size_t i = count(step, "index");
        if (i >= s.sketch.strokes.size()) throw SessionError("there is no stroke " + std::to_string(i));
        s.sketch.strokes.erase(s.sketch.strokes.begin() + long(i));
        canonical["index"] = i;
        refresh_candidates(s);
    } else if (op == "clear_sketch") {
        s.sketch.strokes.clear();
        s.candidates.clear();
    } else if (op == "lambda") {
        double l1 = number(step, "lambda1"), l2 = number(step, "lambda2");
        if (l1 < 0 || l2 < 0) throw SessionError("lambdas must not be negative");
        s.lambda1 = l1, s.lambda2 = l2;
        canonical["lambda1"] = l1, canonical["lambda2"] = l2;
        refresh_candidates(s);
    } else if (op == "top") {
        size_t n = count(step, "top");
        if (n == 0 || n > 1000) throw SessionError("'top' must be within 1..1000");
        s.top = n;
        canonical["top"] = n;
        refresh_candidates(s);
    } else if (op == "choose" || op == "suggestion" || op == "replace") {
        need_class();
        retrieval::PartRef part;
        std::vector<retrieval::Candidate> context;
        std::optional<assembly::Rect> rect;
        std::optional<size_t> replaced;
        if (op == "replace") {
            size_t i = count(step, "index");
            if (i >= s.design.parts.size()) throw SessionError("the design has no part " + std::to_string(i));
            if (s.design.parts[i].mirror_of >= 0) i = size_t(s.design.parts[i].mirror_of);  // a mirror goes with its part
            replaced = i;
            canonical["index"] = i;
        }
        if (op == "choose" || op == "replace") {
            if (step.contains("part")) {
                part = part_from_json(d, step["part"]);
            } else {
                size_t rank = count(step, "rank");
                if (rank >= s.candidates.size())
                    throw SessionError("there is no candidate " + std::to_string(rank) + " (" + std::to_string(s.candidates.size()) +
                                       " shown; sketch a part and name its label first)");
                part = s.candidates[rank].part;
            }
            canonical["rank"] = step.value("rank", 0);
            context = s.candidates;
            rect = assembly::sketch_rect(s.sketch, canvas_of(s));
            // A replacement with nothing sketched takes the place the old part had on the canvas.
            if (replaced && !rect) rect = assembly::projected_rect(s.design.parts[*replaced].mesh, canvas_of(s));
        } else {
            if (step.contains("part")) {
                part = part_from_json(d, step["part"]);
            } else {
                size_t i = count(step, "index");
                if (i >= s.suggestions.size()) throw SessionError("there is no suggestion " + std::to_string(i));
                part = s.suggestions[i];
            }
            canonical["index"] = step.value("index", 0);
            context.push_back({part});
        }
        if (database::class_group(d.models[part.model].object_class) != database::class_group(s.object_class))
            throw SessionError("part " + d.models[part.model].name + " is not of the design's class group");
        canonical["part"] = part_json(d, part);
        if (replaced) assembly::remove_part(s.design, *replaced);
        assembly::add_part(s.design, d.models, {part.model, part.part}, canvas_of(s), rect, options_.assembly);
        // What to add next: the neighbours of the parts the choice was made among.
        if (std::none_of(context.begin(), context.end(), [&](const retrieval::Candidate& c) { return c.part == part; }))
            context.insert(context.begin(), retrieval::Candidate{part});
        retrieval::SuggestionParams sp;
        sp.count = options_.suggestions;
        s.suggestions = retrieval::suggest_adjacent_parts(*index_, context, design_labels(s), sp);
        // Nothing new next to this part (an armrest, once seat and back are there): what is
        // still missing next to any part of the design.
        if (s.suggestions.empty()) {
            std::vector<retrieval::Candidate> all;
            for (const retrieval::PartRef& p : placed_parts(s)) all.push_back({p});
            sp.top_k = all.size();
            s.suggestions = retrieval::suggest_adjacent_parts(*index_, all, design_labels(s), sp);
        }
        s.sketch.strokes.clear();
        s.candidates.clear();
        s.label.clear();
    } else if (op == "remove") {
        size_t i = count(step, "index");
        if (i >= s.design.parts.size()) throw SessionError("the design has no part " + std::to_string(i));
        assembly::remove_part(s.design, i);
        canonical["index"] = i;
        s.suggestions.clear();
        refresh_candidates(s);
    } else {
        throw SessionError("unknown step '" + op + "'");
    }
    step = std::move(canonical);
    return s;
}

const json& Session::apply(const json& step) {
    json recorded = step;
    SessionState next;
    try {
        next = execute(state(), recorded);
    } catch (const nlohmann::json::exception& e) {
        // A field of the wrong type that execute's own checks do not look at: a refused step,
        // not an error of another kind (found by fuzzing design scripts).
        throw SessionError(std::string("a field of the wrong type (") + e.what() + ")");
    }
    steps_.resize(cursor_);
    states_.resize(cursor_ + 1);
    steps_.push_back(std::move(recorded));
    states_.push_back(std::move(next));
    ++cursor_;
    autosave();
    return steps_.back();
}

bool Session::undo() {
    if (!can_undo()) return false;
    --cursor_;
    autosave();
    return true;
}

bool Session::redo() {
    if (!can_redo()) return false;
    ++cursor_;
    autosave();
    return true;
}

std::string Session::to_json_text() const {
    json file = {{"format", "s2d-session"},
                 {"version", kSessionFormatVersion},
                 {"database", {{"models", db().models.size()}, {"fingerprint", database_fingerprint(db())}}},
                 {"steps", steps_},
                 {"cursor", cursor_}};
    file["checksum"] = hex64(text_checksum(file.dump()));
    return file.dump(1) + "\n";
}

void Session::save(const std::filesystem::path& path) const { io::write_file_atomically(path, to_json_text()); }

void Session::autosave() const {
    if (!options_.autosave.empty()) save(options_.autosave);
}

Session Session::load(const std::filesystem::path& path, const retrieval::RetrievalIndex& index, SessionOptions options) try {
    auto refuse = [&](const std::string& why) -> SessionError {
        std::string msg = path.string() + ": " + why;
        std::filesystem::path backup = path.string() + ".autosave";
        if (path.extension() != ".autosave" && std::filesystem::exists(backup)) {
            try {
                json a = io::read_json_file(backup);
                msg += "; its autosave " + backup.string() + " (" + std::to_string(a.value("steps", json::array()).size()) +
                       " steps) can be opened instead";
            } catch (const std::exception&) {
                msg += "; its autosave " + backup.string() + " is damaged too";
            }
        }
        return SessionError(msg);
    };
    json file;
    try {
        file = io::parse_json(io::read_text_file(path), path.string());
    } catch (const io::FileError& e) {
        // Unreadable or too large: said as it is; not JSON: damaged, and the autosave is offered.
        if (std::string(e.what()).find("not valid JSON") == std::string::npos) throw SessionError(e.what());
        throw refuse("damaged or truncated (not complete JSON)");
    }
    if (!file.is_object() || file.value("format", "") != "s2d-session") throw refuse("not an s2d session file");
    if (!file.contains("version") || !file["version"].is_number_integer()) throw refuse("has no format version");
    if (file["version"].get<int>() > kSessionFormatVersion)
        throw refuse("written by a newer s2d (session format " + std::to_string(file["version"].get<int>()) + ", this one reads " +
                     std::to_string(kSessionFormatVersion) + ")");
    std::string stored = file.value("checksum", "");
    json body = file;
    body.erase("checksum");
    if (io::checksums_refuse() && stored != hex64(text_checksum(body.dump()))) throw refuse("damaged (checksum mismatch)");
    if (!file.contains("database") || file["database"].value("fingerprint", "") != database_fingerprint(index.db()))
        throw refuse("made with another database (fingerprints differ)");
    if (!file.contains("steps") || !file["steps"].is_array()) throw refuse("has no steps");
    Session s(index, options);
    s.options_.autosave.clear();  // replaying must not overwrite the autosave it may be offered
    for (size_t i = 0; i < file["steps"].size(); ++i) {
        try {
            s.apply(file["steps"][i]);
        } catch (const std::exception& e) {
            throw refuse("step " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    if (file.contains("cursor") && !file["cursor"].is_number_unsigned()) throw refuse("its cursor is not a step number");
    size_t cursor = file.contains("cursor") ? size_t(file["cursor"].get<uint64_t>()) : s.steps_.size();
    if (cursor > s.steps_.size()) throw refuse("its cursor is past its last step");
    s.cursor_ = cursor;
    s.options_.autosave = options.autosave;
    return s;
} catch (const nlohmann::json::exception& e) {
    // A value of the wrong type where the checks above do not look (nlohmann's value() and
    // get() throw their own errors): refused like any other damage, naming the file.
    throw SessionError(path.string() + ": " + e.what());
}

Session Session::replay(const retrieval::RetrievalIndex& index, const std::vector<json>& steps, size_t cursor, SessionOptions options) {
    if (cursor > steps.size()) throw SessionError("the cursor is past the last step");
    const SessionOptions wanted = options;
    options.autosave.clear();  // nothing is written while replaying
    options.defer_retrieval = false;
    Session s(index, options);
    for (size_t i = 0; i < steps.size(); ++i) {
        try {
            s.apply(steps[i]);
        } catch (const std::exception& e) {
            throw SessionError("step " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    s.cursor_ = cursor;
    s.options_ = wanted;
    return s;
}

}  // namespace s2d::session

namespace s2d::session {

size_t Session::history_bytes() const {
    size_t bytes = 0;
    for (const SessionState& s : states_) {
        for (const assembly::PlacedPart& p : s.design.parts)
            bytes += p.mesh.positions.capacity() * sizeof(glm::vec3) + p.mesh.faces.capacity() * sizeof(glm::uvec3) + sizeof p;
        for (const features::Stroke& st : s.sketch.strokes) bytes += st.points.capacity() * sizeof(st.points[0]);
        bytes += s.candidates.capacity() * sizeof(retrieval::Candidate) + s.suggestions.capacity() * sizeof(retrieval::PartRef) + sizeof s;
    }
    return bytes;
}

}  // namespace s2d::session
