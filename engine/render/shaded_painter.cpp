#include "engine/render/shaded_painter.h"

#include <limits>

namespace s2d::render {

ShadedPicture shaded_framing(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view) {
    glm::vec3 lo(std::numeric_limits<float>::max()), hi(-std::numeric_limits<float>::max());
    for (const ColoredMesh& m : meshes)
        for (const glm::vec3& p : m.mesh->positions) lo = glm::min(lo, p), hi = glm::max(hi, p);
    if (lo.x > hi.x) return {{}, view, glm::vec3(0.0f), 1.0f};                     // nothing to frame: a white picture
    return {meshes, view, 0.5f * (lo + hi), 0.5f * glm::length(hi - lo) * 1.05f};  // as render_shaded
}

std::vector<image::Image8> CpuShadedPainter::paint(const std::vector<ShadedPicture>& pictures, int size) {
    std::vector<image::Image8> out;
    out.reserve(pictures.size());
    for (const ShadedPicture& p : pictures)
        out.push_back(antialiased_
                          ? render_shaded_framed_antialiased(p.meshes, p.view, size, p.centre, p.radius, p.outlines)
                          : render_shaded_framed(p.meshes, p.view, size, p.centre, p.radius, p.outlines));
    return out;
}

std::vector<image::Image8> OutlinedPainter::paint(const std::vector<ShadedPicture>& pictures, int size) {
    std::vector<ShadedPicture> outlined(pictures);
    for (ShadedPicture& p : outlined) p.outlines = true;
    return inner_.paint(outlined, size);
}

ShadedPainter& cpu_painter() {
    static CpuShadedPainter painter(true);
    return painter;
}

}  // namespace s2d::render
