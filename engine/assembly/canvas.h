#pragma once
// The sketching canvas: a square picture of the design space seen from the current view,
// orthographic, centred on the class frame's origin. Every model of a class is centred there
// with a unit bounding-box diagonal (database/model.h), so one fixed framing shows any of
// them whole: the reference model's line drawing, the user's strokes and the design all
// share it, and a stroke's pixels map back to positions in the model's space.
#include <glm/glm.hpp>

#include "engine/contours/view_sphere.h"

namespace s2d::assembly {

struct CanvasView {
    contours::ViewFrame frame = contours::view_frame(glm::vec3(0.0f, 0.0f, 1.0f));
    int size = 480;             // pixels, square
    float half_extent = 0.55f;  // model units from the centre to the canvas edge (radius 0.5 plus a margin)

    float pixels_per_unit() const { return 0.5f * float(size) / half_extent; }
    // A canvas pixel (origin top left, y down) as (right, up) coordinates in the view plane.
    glm::vec2 to_plane(glm::vec2 pixel) const;
    glm::vec2 to_pixel(glm::vec2 plane) const;
    // A point of model space projected into the view plane.
    glm::vec2 project(glm::vec3 p) const { return {glm::dot(p, frame.right), glm::dot(p, frame.up)}; }
    // The model-space point at view-plane coordinates `plane` and depth `depth` toward the camera.
    glm::vec3 unproject(glm::vec2 plane, float depth) const {
        return plane.x * frame.right + plane.y * frame.up + depth * frame.toward_camera;
    }
};

CanvasView canvas_view(float azimuth_deg, float elevation_deg, int size = 480);

}  // namespace s2d::assembly
