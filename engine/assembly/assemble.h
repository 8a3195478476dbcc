#pragma once
// Adding a chosen part to a design, the paper's whole "Part Assembly": fit to the sketch,
// context-aware placement (R1, R2), the stitching scale that keeps smooth joins smooth,
// contact-driven snapping, sewing of open borders, and R3's mirrored counterpart.
#include <optional>
#include <vector>

#include "engine/assembly/canvas.h"
#include "engine/assembly/design.h"
#include "engine/assembly/fit.h"
#include "engine/assembly/snapping.h"
#include "engine/assembly/stitching.h"

namespace s2d::assembly {

struct AssemblyParams {
    SnapParams snap;
    StitchParams stitch;
    bool snapping = true;
    bool stitching = true;
    bool mirror_counterparts = true;  // R3
};

// Appends `part` (and, by R3, its mirrored counterpart) to `design`; returns the indices of
// the design parts added. `sketch`: the sketch's box on `canvas`, or nullopt for a part added
// without one (an accepted suggestion keeps its source size).
std::vector<size_t> add_part(Design& design, const std::vector<database::Model>& models, SourcePart part,
                             const CanvasView& canvas, const std::optional<Rect>& sketch,
                             const AssemblyParams& params = {});

// Removes design part `index` and the parts mirrored from it.
void remove_part(Design& design, size_t index);

// How far design part `index` is from the nearest other part (snapping::mesh_gap), as a share
// of the design's bounding-box diagonal: 0 where it touches one; 1 for a design of one part.
float gap_to_design(const Design& design, size_t index);

// The design parts that stand for `part`'s neighbours in its source model, with the contact
// between them: what snapping and stitching work against.
struct PlacedNeighbour {
    size_t design_part;
    const database::Contact* contact;
};
std::vector<PlacedNeighbour> placed_neighbours(const Design& design, const database::Model& source, int part);

}  // namespace s2d::assembly
