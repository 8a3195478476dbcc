#pragma once
// CPU reference of the contour renderer: the same lines as shaders/contour_*.glsl, found per
// face on the CPU and drawn with a software depth buffer. Slow and plain, to check the GPU.
#include <vector>

#include "engine/contours/contour_mesh.h"
#include "engine/contours/contour_params.h"
#include "engine/contours/view_sphere.h"

namespace s2d::contours {

struct Segment {
    glm::vec3 a, b;
    int kind;  // S2D_SEGMENT_SILHOUETTE, _SUGGESTIVE or _BOUNDARY
};

// The line segments of one view, in object space.
std::vector<Segment> extract_segments(const ContourMesh& mesh, const ViewFrame& view, const ContourParams& params);

// Every view drawn on the CPU (views run in parallel with OpenMP).
LineImages render_contours_cpu(const ContourMesh& mesh, const std::vector<ViewFrame>& views,
                               const ContourParams& params);

}  // namespace s2d::contours
