// Push constants shared by every contour shader, and by engine/contours/contour_renderer.cpp.
// Exactly 128 bytes, the push-constant size every Vulkan device guarantees.
#ifndef S2D_SHADERS_SHARED_CONTOUR_PUSH_H
#define S2D_SHADERS_SHARED_CONTOUR_PUSH_H

#include "shared/layout.h"

#ifdef __cplusplus
namespace s2d::gpu_layout {
#endif

struct ContourPush {
    S2D_REF(VertexRef) vertices;    // #V ContourVertex
    S2D_REF(ViewRef) views;         // #views ContourView
    S2D_REF(PerViewRef) perview;    // #views by #V ContourPerView, view-major
    S2D_REF(IndexRef) faces;        // #F by 3 vertex indices
    S2D_REF(IndexRef) boundary;     // #B by 2 vertex indices of open-border edges
    S2D_REF(SegmentRef) segments;   // capacity ContourSegment
    S2D_REF(CounterRef) counters;   // one ContourCounters
    S2D_REF(IndexRef) creases;      // [0]: #C; then #C by 4: the sharp edges' two vertices and two faces
    vec4 center_radius;             // xyz: centre of the image; w: object-space half extent of the image
    uint vertex_count;
    uint face_count;
    uint boundary_count;
    uint view_count;
    float sc_threshold;             // D_w kr threshold in object units (already divided by feature size^2)
    float line_half_width_px;
    float depth_offset;             // lines are moved this far toward the camera, in depth units [0,1]
    uint image_size;
    uint draw_silhouettes;
    uint draw_suggestive;
    uint draw_boundaries;
    uint atlas_columns;             // 0: one array layer per view; n: views tiled n to a row in layer 0
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
