#pragma once
// A small software renderer of flat-shaded, coloured meshes (orthographic, depth-buffered,
// Lambert light from the viewer's upper left): pictures of models with their parts coloured
// by label, for contact sheets and design previews. (The studio draws with Vulkan; this needs
// no device.)
#include <vector>

#include <glm/glm.hpp>

#include "engine/contours/view_sphere.h"
#include "engine/geometry/mesh.h"
#include "engine/image/png.h"

namespace s2d::render {

struct ColoredMesh {
    const geometry::Mesh* mesh = nullptr;
    glm::vec3 color{0.8f};
};

// Renders into a size x size RGB image on white, framing the meshes' joint bounding sphere.
image::Image8 render_shaded(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size);
// The same with a fixed framing: `centre` in the middle, `radius` from it to the image edge.
// `outlines`: an illustrated look, a dark line along every silhouette and occluding edge (a
// pixel of the object whose neighbour is background or more than kOutlineDepthStep nearer or
// farther).
image::Image8 render_shaded_framed(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view, int size,
                                   glm::vec3 centre, float radius, bool outlines = false);

// The outlines' depth step, as a share of the framing's radius, and their colour.
constexpr float kOutlineDepthStep = 0.08f;
inline const glm::vec3 kOutlineColor{0.16f, 0.16f, 0.19f};
// Anti-aliased: drawn at twice the size and each 2 x 2 block averaged (four samples a pixel, as
// the Vulkan renderer's multisampled pictures).
image::Image8 render_shaded_framed_antialiased(const std::vector<ColoredMesh>& meshes, const contours::ViewFrame& view,
                                               int size, glm::vec3 centre, float radius, bool outlines = false);

// A distinct, stable colour for a label (hashing its name into a pleasant palette).
glm::vec3 label_color(const std::string& label);

}  // namespace s2d::render
