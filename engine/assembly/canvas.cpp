#include "engine/assembly/canvas.h"

namespace s2d::assembly {

glm::vec2 CanvasView::to_plane(glm::vec2 pixel) const {
    float ppu = pixels_per_unit();
    return {(pixel.x - 0.5f * float(size)) / ppu, -(pixel.y - 0.5f * float(size)) / ppu};
}

glm::vec2 CanvasView::to_pixel(glm::vec2 plane) const {
    float ppu = pixels_per_unit();
    return {plane.x * ppu + 0.5f * float(size), -plane.y * ppu + 0.5f * float(size)};
}

CanvasView canvas_view(float azimuth_deg, float elevation_deg, int size) {
    CanvasView c;
    c.frame = contours::view_frame(contours::direction_from_angles(azimuth_deg, elevation_deg));
    c.size = size;
    return c;
}

}  // namespace s2d::assembly
