#pragma once
// Who draws the shaded pictures of sessions, step pictures and exports: the CPU reference
// (render/shaded_cpu) or the Vulkan renderer (render/shaded_gpu), behind one call that takes
// a batch of pictures, so the Vulkan one draws a batch in one pass. Session code sees only
// this interface and needs no device.
#include <vector>

#include "engine/render/shaded_cpu.h"

namespace s2d::render {

// One picture: meshes seen along `view`, `centre` in the middle and `radius` from it to the
// picture's edge (shaded_framing gives render_shaded's framing).
struct ShadedPicture {
    std::vector<ColoredMesh> meshes;
    contours::ViewFrame view;
    glm::vec3 centre{0.0f};
    float radius = 1.0f;
    bool outlines = false;  // dark silhouette and occluding-edge lines (render_shaded_framed's `outlines`)
};
ShadedPicture shaded_framing(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view);

class ShadedPainter {
public:
    virtual ~ShadedPainter() = default;
    // Each picture as size x size RGB on white, in order.
    virtual std::vector<image::Image8> paint(const std::vector<ShadedPicture>& pictures, int size) = 0;
    image::Image8 paint_one(const ShadedPicture& picture, int size) {
        return std::move(paint({picture}, size).front());
    }
};

// The reference, optionally anti-aliased (render_shaded_framed_antialiased). Thread-safe.
class CpuShadedPainter final : public ShadedPainter {
public:
    explicit CpuShadedPainter(bool antialiased = false) : antialiased_(antialiased) {}
    std::vector<image::Image8> paint(const std::vector<ShadedPicture>& pictures, int size) override;

private:
    bool antialiased_;
};

// Another painter's pictures with outlines (s2d design --outlines, the studio's "outlines").
class OutlinedPainter final : public ShadedPainter {
public:
    explicit OutlinedPainter(ShadedPainter& inner) : inner_(inner) {}
    std::vector<image::Image8> paint(const std::vector<ShadedPicture>& pictures, int size) override;

private:
    ShadedPainter& inner_;
};

// The anti-aliased CPU painter, shared: what session code draws with unless given another.
ShadedPainter& cpu_painter();

}  // namespace s2d::render
