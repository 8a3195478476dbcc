#include "engine/session/step_picture.h"

#include <cstdio>

#include "engine/image/text.h"
#include "engine/render/shaded_cpu.h"
#include "engine/session/export.h"
#include "engine/session/canvas_picture.h"
#include "engine/session/gallery.h"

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
    paint_canvas_layers(out.pixels.data(), 3, reference_shadow(session.db(), s), design_lines(s));
    for (const features::Stroke& stroke : s.sketch.strokes) paint_stroke(out.pixels.data(), 3, stroke);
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
    // The gallery, painted together.
    const Gallery gallery = gallery_of(session.db(), s, 16);
    std::vector<render::ShadedPicture> thumbs;
    for (const GalleryEntry& e : gallery.entries)
        thumbs.push_back(render::shaded_framing({{&e.part->mesh, render::label_color(e.part->label)}}, canvas.frame));
    const size_t shown = thumbs.size();
    std::vector<image::Image8> pictures = painter.paint(thumbs, kThumb);
    for (size_t i = 0; i < shown; ++i)
        blit(out, thumbnail(std::move(pictures[i]), gallery_caption(gallery, i)),
             2 * kCanvasSize + 4 + int(i % 4) * kThumb, bar + int(i / 4) * kThumb);
    char footer[256];
    std::snprintf(footer, sizeof footer, "canvas (view %.0f, %.0f; drawing: %s)     design: %zu parts     %s: %zu",
                  s.azimuth, s.elevation, s.label.empty() ? "-" : s.label.c_str(), s.design.parts.size(),
                  gallery.candidates ? "candidates" : "suggestions", shown);
    draw_text(out, 6, kCanvasSize + bar + 6, footer, 1, kInk);
    return out;
}

}  // namespace s2d::session
