#include "engine/evaluation/human_sketch.h"

#include <algorithm>
#include <cmath>
#include <random>

#include "engine/session/line_drawing.h"

namespace s2d::evaluation {
namespace {

using features::LineImage;
using features::Stroke;

// The canvas's view turned by small azimuth and elevation errors (degrees).
assembly::CanvasView turned(assembly::CanvasView canvas, float azimuth_deg, float elevation_deg) {
    const contours::ViewFrame& f = canvas.frame;
    const float a = glm::radians(azimuth_deg), e = glm::radians(elevation_deg);
    // Azimuth about the view's up axis, elevation about its right axis.
    glm::vec3 toward = f.toward_camera * std::cos(a) + f.right * std::sin(a);
    toward = toward * std::cos(e) + f.up * std::sin(e);
    canvas.frame = contours::view_frame(toward);
    return canvas;
}

// The part scaled about its centre by `scale` per axis.
geometry::Mesh rescaled(const geometry::Mesh& part, glm::vec3 scale) {
    geometry::Mesh m = part;
    if (m.positions.empty()) return m;
    glm::vec3 lo = m.positions[0], hi = lo;
    for (glm::vec3 p : m.positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    const glm::vec3 centre = 0.5f * (lo + hi);
    for (glm::vec3& p : m.positions) p = centre + (p - centre) * scale;
    return m;
}

// Douglas-Peucker: the points of `s` that keep it within `tolerance` of itself.
std::vector<glm::vec2> simplified(const std::vector<glm::vec2>& s, float tolerance) {
    if (s.size() < 3 || tolerance <= 0.0f) return s;
    std::vector<char> keep(s.size(), 0);
    keep.front() = keep.back() = 1;
    std::vector<std::pair<size_t, size_t>> spans{{0, s.size() - 1}};
    while (!spans.empty()) {
        auto [a, b] = spans.back();
        spans.pop_back();
        const glm::vec2 d = s[b] - s[a];
        const float len = glm::length(d);
        float worst = 0.0f;
        size_t at = a;
        for (size_t i = a + 1; i < b; ++i) {
            const glm::vec2 v = s[i] - s[a];
            const float dist = len > 0.0f ? std::abs(v.x * d.y - v.y * d.x) / len : glm::length(v);
            if (dist > worst) worst = dist, at = i;
        }
        if (worst > tolerance) {
            keep[at] = 1;
            spans.push_back({a, at});
            spans.push_back({at, b});
        }
    }
    std::vector<glm::vec2> out;
    for (size_t i = 0; i < s.size(); ++i)
        if (keep[i]) out.push_back(s[i]);
    return out;
}

// Strokes whose ends lie within `reach` of each other joined into one, greedily.
std::vector<Stroke> joined(std::vector<Stroke> strokes, float reach) {
    bool merged = true;
    while (merged) {
        merged = false;
        for (size_t i = 0; i < strokes.size() && !merged; ++i)
            for (size_t j = 0; j < strokes.size() && !merged; ++j) {
                if (i == j || strokes[i].points.empty() || strokes[j].points.empty()) continue;
                std::vector<glm::vec2>& a = strokes[i].points;
                std::vector<glm::vec2> b = strokes[j].points;
                if (glm::distance(a.back(), b.back()) < glm::distance(a.back(), b.front()))
                    std::reverse(b.begin(), b.end());
                if (glm::distance(a.back(), b.front()) > reach) continue;
                a.insert(a.end(), b.begin(), b.end());
                strokes.erase(strokes.begin() + std::ptrdiff_t(j));
                merged = true;
            }
    }
    return strokes;
}

// Points every `step` pixels along a polyline, with a smooth random offset.
std::vector<glm::vec2> resampled(const std::vector<glm::vec2>& line, float step, float wobble, std::mt19937_64& rng) {
    std::normal_distribution<float> noise(0.0f, 1.0f);
    std::vector<glm::vec2> out;
    glm::vec2 offset(noise(rng), noise(rng));
    auto emit = [&](glm::vec2 p) {
        offset = 0.85f * offset + 0.15f * glm::vec2(noise(rng), noise(rng));
        out.push_back(p + wobble * offset);
    };
    if (line.empty()) return out;
    emit(line.front());
    float carried = 0.0f;
    for (size_t i = 1; i < line.size(); ++i) {
        const glm::vec2 a = line[i - 1], d = line[i] - a;
        const float len = glm::length(d);
        float t = step - carried;
        for (; t <= len; t += step) emit(a + d * (t / len));
        carried = len - (t - step);
    }
    emit(line.back());
    return out;
}

}  // namespace

LineImage outline_of(const LineImage& drawing) {
    const int w = drawing.width, h = drawing.height;
    // Lines thickened by a pixel so the background cannot leak through a diagonal step.
    std::vector<uint8_t> wall(size_t(w) * size_t(h), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x)
            if (drawing.at(x, y))
                for (int dy = -1; dy <= 1; ++dy)
                    for (int dx = -1; dx <= 1; ++dx)
                        if (x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h)
                            wall[size_t(y + dy) * w + x + dx] = 1;
    std::vector<uint8_t> outside(size_t(w) * size_t(h), 0);
    std::vector<std::pair<int, int>> stack;
    auto visit = [&](int x, int y) {
        if (x < 0 || y < 0 || x >= w || y >= h) return;
        const size_t i = size_t(y) * w + x;
        if (wall[i] || outside[i]) return;
        outside[i] = 1;
        stack.push_back({x, y});
    };
    for (int x = 0; x < w; ++x) visit(x, 0), visit(x, h - 1);
    for (int y = 0; y < h; ++y) visit(0, y), visit(w - 1, y);
    while (!stack.empty()) {
        auto [x, y] = stack.back();
        stack.pop_back();
        visit(x + 1, y), visit(x - 1, y), visit(x, y + 1), visit(x, y - 1);
    }
    LineImage out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            if (!drawing.at(x, y)) continue;
            bool near = false;
            for (int dy = -2; dy <= 2 && !near; ++dy)
                for (int dx = -2; dx <= 2 && !near; ++dx)
                    near =
                        x + dx >= 0 && y + dy >= 0 && x + dx < w && y + dy < h && outside[size_t(y + dy) * w + x + dx];
            if (near) out.at(x, y) = 255;
        }
    return out;
}

features::Sketch human_sketch(const geometry::Mesh& part, const assembly::CanvasView& canvas,
                              const HumanSketchParams& p, uint64_t seed) {
    std::mt19937_64 rng(seed);
    if (p.level <= 0.0f) return session::trace_strokes(session::canvas_line_drawing(part, canvas), {.seed = rng()});
    const float level = p.level;
    std::normal_distribution<float> normal(0.0f, 1.0f);
    std::uniform_real_distribution<float> uniform(0.0f, 1.0f);
    const assembly::CanvasView seen =
        turned(canvas, p.view_error_deg * level * normal(rng), p.view_error_deg * level * normal(rng));
    glm::vec3 scale(1.0f);
    for (int a = 0; a < 3; ++a)
        scale[a] = std::max(0.3f, 1.0f + p.proportion_error * level * (1.0f - p.shadow_pull) * normal(rng));
    const LineImage drawing = session::canvas_line_drawing(rescaled(part, scale), seen);
    const LineImage outline = outline_of(drawing);
    LineImage interior = drawing;
    for (size_t i = 0; i < interior.pixels.size(); ++i)
        if (outline.pixels[i]) interior.pixels[i] = 0;

    // The traced pieces, outline first; interior pieces mostly left out.
    const float dropped = std::min(1.0f, p.interior_dropped * level);
    std::vector<Stroke> pieces =
        session::trace_strokes(outline, {.wobble_px = 0.0f, .drop_fraction = 0.0f, .seed = rng()}).strokes;
    for (Stroke& s :
         session::trace_strokes(interior, {.wobble_px = 0.0f, .drop_fraction = 0.0f, .seed = rng()}).strokes)
        if (uniform(rng) >= dropped) pieces.push_back(std::move(s));
    // A person draws something of a part that shows any line, however small.
    if (pieces.empty())
        pieces = session::trace_strokes(drawing, {.wobble_px = 0.0f, .min_chain_px = 1, .drop_fraction = 0.0f}).strokes;
    pieces = joined(std::move(pieces), p.join_px * level);

    features::Sketch sketch;
    sketch.canvas_width = canvas.size;
    sketch.canvas_height = canvas.size;
    for (const Stroke& piece : pieces) {
        std::vector<glm::vec2> line = simplified(piece.points, p.simplify_px * level);
        if (line.size() >= 2) {
            // Past both ends along the end segments, a random share of the most.
            for (int end = 0; end < 2; ++end) {
                const glm::vec2 tip = end ? line.back() : line.front(), before = end ? line[line.size() - 2] : line[1];
                const glm::vec2 d = tip - before;
                const float len = glm::length(d);
                if (len <= 0.0f) continue;
                const glm::vec2 past = tip + d / len * (p.overshoot_px * level * uniform(rng));
                if (end)
                    line.push_back(past);
                else
                    line.insert(line.begin(), past);
            }
        }
        Stroke s;
        s.points = resampled(line, 4.0f, 1.2f + p.wobble_px * level, rng);
        sketch.strokes.push_back(std::move(s));
    }
    return sketch;
}

}  // namespace s2d::evaluation
