#include "engine/session/steps.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <optional>
#include <string>

#include "engine/assembly/fit.h"
#include "engine/retrieval/suggestions.h"

namespace s2d::session {
namespace {

using nlohmann::json;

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
            if (part >= db.models[m].parts.size())
                throw SessionError("model " + name + " has no part " + std::to_string(part));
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

void need_class(const StepContext& c) {
    if (!c.state.has_class) throw SessionError("pick a class first (a \"class\" step)");
}

void class_step(StepContext& c) {
    const std::string name = text(c.step, "class");
    const auto cls = database::parse_class(name);
    if (!cls) throw SessionError("unknown class '" + name + "'");
    const SessionState& s = c.state;
    SessionState fresh;
    fresh.has_class = true;
    fresh.object_class = *cls;
    fresh.reference_model = reference_model(c.db(), *cls);
    fresh.azimuth = s.azimuth, fresh.elevation = s.elevation;  // the view and the settings stay
    fresh.lambda1 = s.lambda1, fresh.lambda2 = s.lambda2, fresh.top = s.top;
    fresh.sketch.canvas_width = fresh.sketch.canvas_height = kCanvasSize;
    fresh.design.object_class = *cls;
    fresh.serial = s.serial;
    c.state = std::move(fresh);
    c.canonical["class"] = database::class_name(*cls);
}

void view_step(StepContext& c) {
    const float az = float(number(c.step, "azimuth")), el = float(number(c.step, "elevation"));
    if (el < -90.0f || el > 90.0f) throw SessionError("'elevation' must be within -90..90 degrees");
    c.state.azimuth = az, c.state.elevation = el;
    c.canonical["azimuth"] = az, c.canonical["elevation"] = el;
    c.refresh_candidates(c.state);
}

void label_step(StepContext& c) {
    need_class(c);
    const std::string label = text(c.step, "label");
    const auto& labels = database::class_labels(c.state.object_class);
    if (std::find(labels.begin(), labels.end(), label) == labels.end())
        throw SessionError("'" + label + "' is no " + database::class_name(c.state.object_class) + " label");
    c.state.label = label;
    c.canonical["label"] = label;
    c.refresh_candidates(c.state);
}

void stroke_step(StepContext& c) {
    need_class(c);
    features::Stroke stroke;
    try {
        stroke = features::parse_stroke(c.step, features::kStrokeReachFactor * float(kCanvasSize));
    } catch (const features::SketchError& e) {
        throw SessionError(std::string("stroke: ") + e.what());
    }
    json pts = json::array();
    for (glm::vec2 v : stroke.points) pts.push_back({v.x, v.y});
    c.canonical["points"] = pts;
    if (!stroke.pressure.empty()) c.canonical["pressure"] = stroke.pressure;
    c.state.sketch.strokes.push_back(std::move(stroke));
    c.refresh_candidates(c.state);
}

void erase_stroke_step(StepContext& c) {
    const size_t i = count(c.step, "index");
    if (i >= c.state.sketch.strokes.size()) throw SessionError("there is no stroke " + std::to_string(i));
    c.state.sketch.strokes.erase(c.state.sketch.strokes.begin() + long(i));
    c.canonical["index"] = i;
    c.refresh_candidates(c.state);
}

void clear_sketch_step(StepContext& c) {
    c.state.sketch.strokes.clear();
    c.state.candidates.clear();
}

void lambda_step(StepContext& c) {
    const double l1 = number(c.step, "lambda1"), l2 = number(c.step, "lambda2");
    if (l1 < 0 || l2 < 0) throw SessionError("lambdas must not be negative");
    c.state.lambda1 = l1, c.state.lambda2 = l2;
    c.canonical["lambda1"] = l1, c.canonical["lambda2"] = l2;
    c.refresh_candidates(c.state);
}

void top_step(StepContext& c) {
    const size_t n = count(c.step, "top");
    if (n == 0 || n > 1000) throw SessionError("'top' must be within 1..1000");
    c.state.top = n;
    c.canonical["top"] = n;
    c.refresh_candidates(c.state);
}

void remove_step(StepContext& c) {
    const size_t i = count(c.step, "index");
    if (i >= c.state.design.parts.size()) throw SessionError("the design has no part " + std::to_string(i));
    assembly::remove_part(c.state.design, i);
    c.canonical["index"] = i;
    c.state.suggestions.clear();
    c.refresh_candidates(c.state);
}

// A part placed (chosen, accepted or in place of another) and what to add next: the
// neighbours of the parts the choice was made among (`context`).
void place(StepContext& c, retrieval::PartRef part, std::vector<retrieval::Candidate> context,
           std::optional<assembly::Rect> rect, std::optional<size_t> replaced) {
    const database::Database& d = c.db();
    SessionState& s = c.state;
    if (database::class_group(d.models[part.model].object_class) != database::class_group(s.object_class))
        throw SessionError("part " + d.models[part.model].name + " is not of the design's class group");
    c.canonical["part"] = part_json(d, part);
    if (replaced) assembly::remove_part(s.design, *replaced);
    assembly::add_part(s.design, d.models, {part.model, part.part}, canvas_of(s), rect, c.options.assembly);
    if (std::none_of(context.begin(), context.end(), [&](const retrieval::Candidate& k) { return k.part == part; }))
        context.insert(context.begin(), retrieval::Candidate{part});
    retrieval::SuggestionParams sp;
    sp.count = c.options.suggestions;
    s.suggestions = retrieval::suggest_adjacent_parts(c.index, context, design_labels(s), sp);
    // Nothing new next to this part (an armrest, once seat and back are there): what is still
    // missing next to any part of the design.
    if (s.suggestions.empty()) {
        std::vector<retrieval::Candidate> all;
        for (const retrieval::PartRef& p : placed_parts(s)) all.push_back({p});
        sp.top_k = all.size();
        s.suggestions = retrieval::suggest_adjacent_parts(c.index, all, design_labels(s), sp);
    }
    s.sketch.strokes.clear();
    s.candidates.clear();
    s.label.clear();
}

// "choose" and "replace": the candidate of a rank, or the part named, fitted to the sketch.
void choose_or_replace(StepContext& c, std::optional<size_t> replaced) {
    need_class(c);
    const SessionState& s = c.state;
    retrieval::PartRef part;
    if (c.step.contains("part")) {
        part = part_from_json(c.db(), c.step["part"]);
    } else {
        const size_t rank = count(c.step, "rank");
        if (rank >= s.candidates.size())
            throw SessionError("there is no candidate " + std::to_string(rank) + " (" +
                               std::to_string(s.candidates.size()) + " shown; sketch a part and name its label first)");
        part = s.candidates[rank].part;
    }
    c.canonical["rank"] = c.step.value("rank", 0);
    std::optional<assembly::Rect> rect = assembly::sketch_rect(s.sketch, canvas_of(s));
    // A replacement with nothing sketched takes the place the old part had on the canvas.
    if (replaced && !rect) rect = assembly::projected_rect(s.design.parts[*replaced].mesh, canvas_of(s));
    place(c, part, s.candidates, rect, replaced);
}

void choose_step(StepContext& c) { choose_or_replace(c, std::nullopt); }

void replace_step(StepContext& c) {
    need_class(c);
    size_t i = count(c.step, "index");
    if (i >= c.state.design.parts.size()) throw SessionError("the design has no part " + std::to_string(i));
    if (c.state.design.parts[i].mirror_of >= 0)
        i = size_t(c.state.design.parts[i].mirror_of);  // a mirror goes with its part
    c.canonical["index"] = i;
    choose_or_replace(c, i);
}

void suggestion_step(StepContext& c) {
    need_class(c);
    retrieval::PartRef part;
    if (c.step.contains("part")) {
        part = part_from_json(c.db(), c.step["part"]);
    } else {
        const size_t i = count(c.step, "index");
        if (i >= c.state.suggestions.size()) throw SessionError("there is no suggestion " + std::to_string(i));
        part = c.state.suggestions[i];
    }
    c.canonical["index"] = c.step.value("index", 0);
    place(c, part, {retrieval::Candidate{part}}, std::nullopt, std::nullopt);
}

const std::map<std::string, void (*)(StepContext&)>& step_table() {
    static const std::map<std::string, void (*)(StepContext&)> table = {
        {"class", class_step},
        {"view", view_step},
        {"label", label_step},
        {"stroke", stroke_step},
        {"erase_stroke", erase_stroke_step},
        {"clear_sketch", clear_sketch_step},
        {"lambda", lambda_step},
        {"top", top_step},
        {"choose", choose_step},
        {"suggestion", suggestion_step},
        {"replace", replace_step},
        {"remove", remove_step},
    };
    return table;
}

}  // namespace

void execute_step(StepContext& c) {
    if (!c.step.is_object()) throw SessionError("a step must be a JSON object");
    const std::string op = text(c.step, "op");
    const auto it = step_table().find(op);
    if (it == step_table().end()) throw SessionError("unknown step '" + op + "'");
    c.canonical = {{"op", op}};
    it->second(c);
}

}  // namespace s2d::session
