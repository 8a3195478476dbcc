#pragma once
// Silhouettes and suggestive contours of a mesh from many views at once, on the GPU.
//
// One submission per mesh draws every view: a compute pass evaluates n.v, kr and D_w kr per
// (vertex, view); a second finds the zero-crossing segments per (face, view) and appends them
// to one buffer; one instanced draw writes the mesh's depth into every layer of a 2D array
// image (gl_Layer = view), and one indirect draw expands every segment to a quad in its view's
// layer, depth-tested against it (hidden lines removed). The layers are read back as bytes.
// The CPU reference is contour_cpu.h.
#include <memory>
#include <vector>

#include "engine/contours/contour_mesh.h"
#include "engine/contours/contour_params.h"
#include "engine/contours/view_sphere.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"
#include "engine/gpu/descriptor_sets.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/timer.h"

namespace s2d::contours {

struct ContourTimings {
    // GPU time of each stage, from timestamps. (lavapipe runs the two compute passes so that
    // a timestamp between them is not meaningful, so they are reported together.)
    double compute_ms = 0.0;  // n.v, kr, D_w kr per (vertex, view), then segments per (face, view)
    double raster_ms = 0.0;   // depth of the mesh and the lines, every view
    double readback_ms = 0.0;
    double gpu_ms = 0.0;    // all passes
    uint32_t segments = 0;  // line segments drawn
    int attempts = 0;       // 2 when the segment buffer had to grow
};

class ContourRenderer {
public:
    ContourRenderer(gpu::Context& context, const ContourParams& params, ViewBatching batching = ViewBatching::Layers);

    // Draws `views` of `mesh`; the result has one layer per view.
    LineImages render(const ContourMesh& mesh, const std::vector<ViewFrame>& views);
    // Several meshes back to back with the same views (pipelines and buffers are reused).
    std::vector<LineImages> render_all(const std::vector<const ContourMesh*>& meshes,
                                       const std::vector<ViewFrame>& views);

    const ContourTimings& last_timings() const { return timings_; }
    const ContourParams& params() const { return params_; }

private:
    void ensure_targets(int views);
    uint32_t atlas_columns(int views) const;
    void ensure_buffer(gpu::Buffer& buffer, VkDeviceSize size, VkBufferUsageFlags usage, gpu::MemoryKind kind);
    bool try_render(const ContourMesh& mesh, int views, uint32_t capacity, LineImages& out, uint32_t& emitted);
    void raster_in_compute(VkCommandBuffer cmd, const ContourMesh& mesh, const ContourSetup& setup, uint32_t views,
                           uint32_t capacity);

    gpu::Context& context_;
    ContourParams params_;
    ViewBatching batching_;
    gpu::Pipeline perview_;
    gpu::Pipeline segments_;
    gpu::Pipeline finish_;
    gpu::Pipeline depth_;
    gpu::Pipeline lines_;
    gpu::GpuTimer timer_;
    gpu::Image color_;
    gpu::Image depth_image_;
    uint32_t target_width_ = 0, target_height_ = 0, target_layers_ = 0;
    gpu::Buffer vertex_buffer_, index_buffer_, boundary_buffer_, crease_buffer_, view_buffer_;
    gpu::Buffer perview_buffer_, segment_buffer_, counter_buffer_, counter_readback_, pixel_readback_;
    std::unique_ptr<gpu::DescriptorSets> texel_sets_;  // the compute passes' per-lane data as texels
    VkDescriptorSet texel_set_ = VK_NULL_HANDLE;
    std::vector<gpu::UniqueBufferView> texel_views_;
    gpu::Pipeline raster_depth_, raster_lines_;  // ViewBatching::Compute
    gpu::Buffer raster_depth_buffer_, raster_pixels_;
    ContourTimings timings_;
};

}  // namespace s2d::contours
