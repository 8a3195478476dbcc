#pragma once
// The shaded pictures of render/shaded_cpu drawn with Vulkan: the same framing, label colours
// and two-sided Lambert light per face, rasterised with a depth buffer into an offscreen image
// and read back. shaded_cpu stays the reference (tests/render_shaded_gpu_test: the two agree
// pixel for pixel but for the edges of triangles, where the rasterisation rules differ).
// The meshes go to a device-local vertex buffer once: a picture of the same meshes (by
// content: an XXH3 of their vertices, faces and colours) from another view or framing, as
// when orbiting, draws from the buffer already there. Not thread-safe: one renderer per thread.
#include <vector>

#include "engine/gpu/buffer.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/render/shaded_cpu.h"

namespace s2d::render {

class ShadedRendererGpu {
public:
    explicit ShadedRendererGpu(gpu::Context& context);

    // render_shaded_framed's picture: size x size RGB on white.
    image::Image8 render_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size, glm::vec3 centre,
                                float radius);
    // render_shaded's: framing the meshes' joint bounding sphere.
    image::Image8 render(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size);

private:
    void ensure_target(int size);
    // Fills the vertex buffers with `meshes` unless they hold them already; true when the
    // device-local buffer must be refreshed from the staging one.
    bool prepare_vertices(const std::vector<ColoredMesh>& meshes);

    gpu::Context& context_;
    gpu::Pipeline pipeline_;
    int size_ = 0;
    gpu::Image color_, depth_;
    gpu::Buffer readback_;
    gpu::Buffer staging_;   // per face corner: position, face normal, colour (9 floats)
    gpu::Buffer vertices_;  // the same on the device
    uint32_t corners_ = 0;  // corners in the buffers
    uint64_t content_ = 0;  // what they hold (0: nothing yet)
};

}  // namespace s2d::render
