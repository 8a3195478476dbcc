#include "engine/features/strokes.h"

#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

#include <nlohmann/json.hpp>

namespace s2d::features {
namespace {

[[noreturn]] void fail(const std::string& origin, const std::string& what) { throw SketchError(origin + ": " + what); }

}  // namespace

Stroke parse_stroke(const nlohmann::json& js, float limit) {
    if (!js.is_object() || !js.contains("points") || !js["points"].is_array()) throw SketchError("missing \"points\"");
    Stroke stroke;
    size_t pi = 0;
    for (const auto& jp : js["points"]) {
        const std::string at = "point " + std::to_string(pi);
        // JSON has no NaN; files written by other tools spell it as null or a string.
        if (!jp.is_array() || jp.size() != 2 || !jp[0].is_number() || !jp[1].is_number())
            throw SketchError(at + ": must be [x, y], two numbers (NaN is not one)");
        const glm::vec2 p(jp[0].get<double>(), jp[1].get<double>());
        if (!std::isfinite(p.x) || !std::isfinite(p.y)) throw SketchError(at + ": coordinate is not finite");
        if (std::abs(p.x) > limit || std::abs(p.y) > limit)
            throw SketchError(at + ": coordinate (" + std::to_string(p.x) + ", " + std::to_string(p.y) +
                              ") is absurdly far outside the canvas");
        stroke.points.push_back(p);
        ++pi;
    }
    if (stroke.points.empty()) throw SketchError("has no points");
    if (js.contains("pressure")) {
        const auto& jpr = js["pressure"];
        if (!jpr.is_array() || jpr.size() != stroke.points.size())
            throw SketchError("\"pressure\" must have one value per point");
        for (const auto& v : jpr) {
            if (!v.is_number()) throw SketchError("pressure values must be numbers");
            stroke.pressure.push_back(std::clamp(v.get<float>(), 0.0f, 1.0f));
        }
    }
    return stroke;
}

Sketch parse_sketch(const std::string& text, const std::string& origin) try {
    nlohmann::json j;
    try {
        j = io::parse_json(text, origin);
    } catch (const io::FileError& e) {
        throw SketchError(e.what());
    }
    if (!j.is_object()) fail(origin, "expected a JSON object");
    if (j.value("format", "") != "s2d-strokes")
        fail(origin, "not an s2d stroke file (\"format\" must be \"s2d-strokes\")");
    if (!j.contains("version") || !j["version"].is_number_integer()) fail(origin, "missing integer \"version\"");
    int version = j["version"].get<int>();
    if (version > kStrokeFormatVersion)
        fail(origin, "format version " + std::to_string(version) + " is newer than this s2d reads (" +
                         std::to_string(kStrokeFormatVersion) + ")");
    Sketch sketch;
    if (j.contains("canvas")) {
        const auto& c = j["canvas"];
        if (!c.is_array() || c.size() != 2 || !c[0].is_number() || !c[1].is_number())
            fail(origin, "\"canvas\" must be [width, height]");
        sketch.canvas_width = c[0].get<int>();
        sketch.canvas_height = c[1].get<int>();
        if (sketch.canvas_width < 1 || sketch.canvas_height < 1 || sketch.canvas_width > 16384 ||
            sketch.canvas_height > 16384)
            fail(origin, "canvas size must be within 1..16384");
    }
    if (!j.contains("strokes") || !j["strokes"].is_array()) fail(origin, "missing array \"strokes\"");
    const float limit = kStrokeReachFactor * float(std::max(sketch.canvas_width, sketch.canvas_height));
    size_t si = 0;
    for (const auto& js : j["strokes"]) {
        try {
            sketch.strokes.push_back(parse_stroke(js, limit));
        } catch (const SketchError& e) {
            fail(origin, "stroke " + std::to_string(si) + ": " + e.what());
        }
        ++si;
    }
    return sketch;
} catch (const nlohmann::json::exception& e) {
    // A value of the wrong type where the checks above do not look (nlohmann's value() and
    // get() throw their own errors): refused like any other damage, naming the file.
    throw SketchError(origin + ": " + e.what());
}

Sketch read_sketch(const std::filesystem::path& path) {
    std::string text;
    try {
        text = io::read_text_file(path);
    } catch (const io::FileError& e) {
        throw SketchError(e.what());
    }
    if (text.empty()) throw SketchError(path.string() + ": file is empty");
    return parse_sketch(text, path.string());
}

std::string sketch_to_json(const Sketch& sketch) {
    nlohmann::json j;
    j["format"] = "s2d-strokes";
    j["version"] = kStrokeFormatVersion;
    j["canvas"] = {sketch.canvas_width, sketch.canvas_height};
    j["strokes"] = nlohmann::json::array();
    for (const Stroke& s : sketch.strokes) {
        nlohmann::json js;
        js["points"] = nlohmann::json::array();
        for (glm::vec2 p : s.points) js["points"].push_back({p.x, p.y});
        if (!s.pressure.empty()) js["pressure"] = s.pressure;
        j["strokes"].push_back(std::move(js));
    }
    return j.dump();
}

void check_not_empty(const Sketch& sketch, const std::string& origin) {
    for (const Stroke& s : sketch.strokes)
        if (!s.points.empty()) return;
    throw SketchError(origin + ": the sketch is empty (no strokes with points)");
}

void stamp_segment(uint8_t* pixels, int width, int height, int channels, glm::vec2 a, glm::vec2 b, float radius,
                   const uint8_t* colour) {
    const int x0 = std::max(0, int(std::floor(std::min(a.x, b.x) - radius)));
    const int x1 = std::min(width - 1, int(std::ceil(std::max(a.x, b.x) + radius)));
    const int y0 = std::max(0, int(std::floor(std::min(a.y, b.y) - radius)));
    const int y1 = std::min(height - 1, int(std::ceil(std::max(a.y, b.y) + radius)));
    const int set = std::min(channels, 3);
    const glm::vec2 d = b - a;
    const float len2 = glm::dot(d, d);
    for (int y = y0; y <= y1; ++y)
        for (int x = x0; x <= x1; ++x) {
            const glm::vec2 p(float(x) + 0.5f, float(y) + 0.5f);
            const float t = len2 > 0.0f ? std::clamp(glm::dot(p - a, d) / len2, 0.0f, 1.0f) : 0.0f;
            const glm::vec2 q = a + t * d - p;
            if (glm::dot(q, q) > radius * radius) continue;
            uint8_t* px = pixels + (size_t(y) * size_t(width) + size_t(x)) * size_t(channels);
            for (int c = 0; c < set; ++c) px[c] = colour[c];
        }
}

LineImage rasterize_mapped(const Sketch& sketch, int width, int height, float scale, glm::vec2 offset,
                           const RasterParams& params) {
    LineImage image(width, height);
    const float r = 0.5f * params.line_width_px;
    const uint8_t on = 255;
    for (const Stroke& s : sketch.strokes) {
        if (s.points.empty()) continue;
        glm::vec2 prev = s.points[0] * scale + offset;
        if (s.points.size() == 1) stamp_segment(image.pixels.data(), width, height, 1, prev, prev, r, &on);
        for (size_t i = 1; i < s.points.size(); ++i) {
            glm::vec2 p = s.points[i] * scale + offset;
            stamp_segment(image.pixels.data(), width, height, 1, prev, p, r, &on);
            prev = p;
        }
    }
    return image;
}

LineImage rasterize(const Sketch& sketch, const RasterParams& params) {
    return rasterize_mapped(sketch, sketch.canvas_width, sketch.canvas_height, 1.0f, glm::vec2(0.0f), params);
}

}  // namespace s2d::features
