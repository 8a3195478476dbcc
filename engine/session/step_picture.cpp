#include "engine/session/step_picture.h"

#include <cstdio>

#include "engine/image/text.h"
#include "engine/render/shaded_cpu.h"
#include "engine/session/export.h"
#include "engine/session/line_drawing.h"

namespace s2d::session {
namespace {

constexpr int kThumb = kCanvasSize / 4;
const uint8_t kInk[3] = {30, 30, 40};

void blit(image::Image8& dst, const image::Image8& src, int x0, int y0) {
    for (int y = 0; y < src.height && y0 + y < dst.height; ++y)
        for (int x = 0; x < src.width && x0 + x < dst.width; ++x)
            for (int c = 0; c < 3; ++c) dst.at(x0 + x, y0 + y)[c] = src.at(x, y)[src.channels == 3 ? c : 0];
}

void frame(image::Image8& img, int x0, int y0, int w, int h, uint8_t v) {
    for (int x = x0; x < x0 + w; ++x)
        for (int c = 0; c < 3; ++c) img.at(x, y0)[c] = img.at(x, y0 + h - 1)[c] = v;
    for (int y = y0; y < y0 + h; ++y)
        for (int c = 0; c < 3; ++c) img.at(x0, y)[c] = img.at(x0 + w - 1, y)[c] = v;
}

image::Image8 thumbnail(image::Image8 t, const std::string& text) {
    draw_text(t, 3, kThumb - 12, text, 1, kInk);
    frame(t, 0, 0, kThumb, kThumb, 200);
    return t;
}

}  // namespace

image::Image8 render_canvas(const Session& session) {
    const SessionState& s = session.state();
    image::Image8 out(kCanvasSize, kCanvasSize, 3, 255);
    if (!s.has_class) return out;
    assembly::CanvasView canvas = canvas_of(s);
    // The shadow: the reference model's lines, light, as in ShadowDraw.
    geometry::Mesh reference;
    for (const database::Part& p : session.db().models[s.reference_model].parts) geometry::append(reference, p.mesh);
    features::LineImage shadow = canvas_line_drawing(reference, canvas);
    // The design so far, a little darker, so the next part is drawn against it.
    geometry::Mesh placed;
    for (const assembly::PlacedPart& p : s.design.parts) geometry::append(placed, p.mesh);
    features::LineImage design = canvas_line_drawing(placed, canvas);
    features::LineImage strokes = features::rasterize(s.sketch, {2.5f});
    for (int y = 0; y < kCanvasSize; ++y)
        for (int x = 0; x < kCanvasSize; ++x) {
            uint8_t* px = out.at(x, y);
            if (shadow.at(x, y)) px[0] = px[1] = px[2] = 205;
            if (design.at(x, y)) px[0] = 120, px[1] = 130, px[2] = 150;
            if (x < strokes.width && y < strokes.height && strokes.at(x, y)) px[0] = 20, px[1] = 60, px[2] = 200;
        }
    return out;
}

image::Image8 render_step_picture(const Session& session, const std::string& caption, render::ShadedPainter& painter) {
    const SessionState& s = session.state();
    const int bar = 22;
    image::Image8 out(3 * kCanvasSize + 4, kCanvasSize + 2 * bar, 3, 240);
    draw_text(out, 6, 5, caption, 2, kInk);
    blit(out, render_canvas(session), 0, bar);
    assembly::CanvasView canvas = canvas_of(s);
    blit(out, render_design_shaded(s.design, canvas, painter), kCanvasSize + 2, bar);
    // The gallery: candidates while sketching, suggestions after a placement, painted together.
    bool candidates = !s.candidates.empty();
    std::vector<render::ShadedPicture> thumbs;
    std::vector<std::string> labels;
    for (size_t i = 0; i < 16; ++i) {
        const database::Part* part = nullptr;
        char label[64];
        if (candidates && i < s.candidates.size()) {
            const retrieval::Candidate& c = s.candidates[i];
            part = &session.db().models[c.part.model].parts[c.part.part];
            std::snprintf(label, sizeof label, "%zu  %.3f", i, c.score);
        } else if (!candidates && i < s.suggestions.size()) {
            part = &session.db().models[s.suggestions[i].model].parts[s.suggestions[i].part];
            std::snprintf(label, sizeof label, "%zu  %s", i, part->label.c_str());
        }
        if (!part) break;
        thumbs.push_back(render::shaded_framing({{&part->mesh, render::label_color(part->label)}}, canvas.frame));
        labels.push_back(label);
    }
    const size_t shown = thumbs.size();
    std::vector<image::Image8> pictures = painter.paint(thumbs, kThumb);
    for (size_t i = 0; i < shown; ++i)
        blit(out, thumbnail(std::move(pictures[i]), labels[i]), 2 * kCanvasSize + 4 + int(i % 4) * kThumb, bar + int(i / 4) * kThumb);
    char footer[256];
    std::snprintf(footer, sizeof footer, "canvas (view %.0f, %.0f; drawing: %s)     design: %zu parts     %s: %zu", s.azimuth, s.elevation,
                  s.label.empty() ? "-" : s.label.c_str(), s.design.parts.size(), candidates ? "candidates" : "suggestions", shown);
    draw_text(out, 6, kCanvasSize + bar + 6, footer, 1, kInk);
    return out;
}

}  // namespace s2d::session
