#pragma once
// Parameters of the line drawings (silhouettes and suggestive contours) of a mesh, and the
// images they are drawn into. Shared by the GPU renderer and its CPU reference.
#include <cstdint>
#include <span>
#include <vector>

#include <glm/glm.hpp>

namespace s2d::contours {

enum class CullMode {
    Automatic,  // back faces culled for closed meshes, where they can never occlude
    Back,
    None,
};

// How the Vulkan renderer lays out the views of one submission: a scheduling choice, not a
// drawing parameter (every mode draws the same lines), so it is the renderer's, not ContourParams'.
// On lavapipe the two graphics modes run at the same speed (its single-threaded vertex stage is
// the bottleneck, bench/contours_bench) and the compute rasteriser uses every core; layers have
// no image-size limit and suit GPUs.
enum class ViewBatching {
    Atlas,    // views tiled in a grid in one 2D image
    Layers,   // one layer of a 2D array image per view (gl_Layer)
    Compute,  // no graphics pipeline: depth and lines rasterised by compute shaders
};

// Which drawing rules made a database's drawings; raised when they change, so a cached
// database drawn by older rules is rebuilt. 2: silhouettes at sharp creases (contour_mesh.h).
// 3: the suggestive-contour threshold scaled by rtsc's feature size, not the median edge.
inline constexpr int kDrawingVersion = 3;

struct ContourParams {
    int image_size = 320;        // square images, the paper's 320 x 320
    float line_width_px = 1.5f;  // drawn line width in pixels
    // Suggestive contours are kept where D_w kr > sc_threshold / feature_size^2, with rtsc's
    // feature size (rtsc_feature_size; 0.01 is rtsc's default threshold).
    float sc_threshold = 0.01f;
    // rtsc's fading of weak suggestive contours: there a line's opacity is e / (e + fade) where
    // e = (D_w kr - threshold) feature_size^2, so lines just above the threshold are faint; rtsc
    // uses 0.03 when fading is on. These drawings are binary, so a faded line is drawn where it
    // would be at least half opaque: e >= sc_fade. 0 draws every line above the threshold.
    float sc_fade = 0.0f;
    // Lines are moved toward the camera by this many median edge lengths before the depth test,
    // so a line lying on the surface is not hidden by the surface's own facets.
    float depth_offset = 1.5f;
    float margin = 0.05f;  // image half extent = bounding radius * (1 + margin)
    bool silhouettes = true;
    bool suggestive = true;
    bool boundaries = true;  // open borders of meshes (parts cut out of a model)
    CullMode cull = CullMode::Automatic;

    bool operator==(const ContourParams&) const = default;
};

// Line images of one mesh: `views` layers of size x size bytes, 255 on a line, 0 elsewhere.
struct LineImages {
    int size = 0;
    int views = 0;
    std::vector<uint8_t> pixels;  // views by size by size, row 0 at the top

    std::span<const uint8_t> view(int i) const {
        return {pixels.data() + size_t(i) * size_t(size) * size_t(size), size_t(size) * size_t(size)};
    }
    std::span<uint8_t> view(int i) {
        return {pixels.data() + size_t(i) * size_t(size) * size_t(size), size_t(size) * size_t(size)};
    }
    // Number of line pixels in view i.
    size_t line_pixels(int i) const;
};

}  // namespace s2d::contours
