#pragma once
// Fitting a chosen part to the user's sketch (paper, "Part Assembly"): the part is scaled so
// that its 2D bounding box, projected from the current view, fits the sketch's, and moved so
// the two boxes share their centre. Depth, which a sketch cannot give, is the part's own
// depth in its source model (scaled with it); the placement rules correct it against the
// parts already placed.
#include <optional>

#include "engine/assembly/canvas.h"
#include "engine/assembly/part_transform.h"
#include "engine/features/strokes.h"

namespace s2d::assembly {

struct Rect {
    glm::vec2 lo{0.0f}, hi{0.0f};
    glm::vec2 size() const { return hi - lo; }
    glm::vec2 centre() const { return 0.5f * (lo + hi); }
};

// The sketch's bounding box in view-plane coordinates; nullopt for a sketch without points.
std::optional<Rect> sketch_rect(const features::Sketch& sketch, const CanvasView& canvas);
// The mesh's projected bounding box in view-plane coordinates.
Rect projected_rect(const geometry::Mesh& mesh, const CanvasView& canvas);

// One uniform scale: the geometric mean of the width and height ratios, or the ratio of the
// longer side alone when the sketch is nearly a line in one direction (a thin stroke says
// nothing about its thickness).
PartTransform fit_to_sketch(const geometry::Mesh& part, const CanvasView& canvas, const Rect& sketch);

}  // namespace s2d::assembly
