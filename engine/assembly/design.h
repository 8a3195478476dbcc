#pragma once
// The object being designed: the parts placed so far, each with where it came from, how it was
// moved there and the deformed mesh that snapping and stitching made of it.
#include <cstdint>
#include <string>
#include <vector>

#include "engine/database/model.h"
#include "engine/assembly/part_transform.h"

namespace s2d::assembly {

struct SourcePart {
    uint32_t model = 0, part = 0;  // indices into the database
    bool operator==(const SourcePart&) const = default;
};

// Measured while a part was assembled (milliseconds per stage and the snapping's quality).
struct AssemblyReport {
    double fit_ms = 0, placement_ms = 0, snapping_ms = 0, stitching_ms = 0;
    int contacts_snapped = 0;
    float max_contact_distance = 0.0f;  // after snapping, to the neighbour's surface (model units)
    float rigidity_error = 0.0f;        // RMS distance of vertices from their shape-matching goals / part diagonal
    float edge_strain = 0.0f;           // mean |relative edge-length change|
    int inverted_faces = 0;
    int seam_vertices = 0;       // open-border vertices sewn to a neighbour's border
    bool smooth_scaled = false;  // a connector's local smoothness was kept by scaling
    double total_ms() const { return fit_ms + placement_ms + snapping_ms + stitching_ms; }
};

struct PlacedPart {
    SourcePart source;
    std::string label;
    PartTransform transform;  // source model frame -> design, before deformation
    geometry::Mesh mesh;      // in the design, deformed
    int mirror_of = -1;       // placed by rule R3 as the mirror image of this design part
    AssemblyReport report;
};

struct Design {
    database::ObjectClass object_class = database::ObjectClass::Chair;
    std::vector<PlacedPart> parts;
};

}  // namespace s2d::assembly
