// Push constants of the compute rasteriser (shaders/contour_raster_*.comp.glsl and
// engine/contours/contour_renderer.cpp, ViewBatching::Compute).
#ifndef S2D_SHADERS_SHARED_CONTOUR_RASTER_PUSH_H
#define S2D_SHADERS_SHARED_CONTOUR_RASTER_PUSH_H

#include "shared/layout.h"

#ifdef __cplusplus
namespace s2d::gpu_layout {
#endif

struct ContourRasterPush {
    vec4 center_radius;                   // as ContourPush (first: a vec4 is 16-byte aligned in GLSL, 4 in C++)
    S2D_REF(RasterViewRef) views;         // #views ContourView (the depth pass reads vertices, faces
                                          // and views as texels: shared/contour_texels.glsl)
    S2D_REF(RasterSegmentRef) segments;   // the segment pass's output
    S2D_REF(RasterCounterRef) counters;   // its counters (how many segments it stored)
    S2D_REF(RasterWordRef) depth;         // #views by size^2 uints: float bits of the nearest depth (1.0 when empty)
    S2D_REF(RasterWordRef) pixels;        // #views by size^2 bytes, 4 to a uint: 255 on a line
    uint face_count;
    uint view_count;
    uint image_size;
    uint cull_back_faces;
    float line_half_width_px;
    float depth_offset;
    uint pad0;
    uint pad1;
};

#ifdef __cplusplus
}  // namespace s2d::gpu_layout
#endif

#endif
