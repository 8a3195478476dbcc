#pragma once
// Meshes written two-sided (every triangle twice, once per winding, as PartNet's and many
// ShapeNet models are) made one-sided: normals, curvature, volume and which side is the
// outside are only defined for one copy of each triangle, wound the same way as its neighbours.
#include <cstddef>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

struct OneSidedReport {
    size_t duplicate_faces = 0;  // triangles dropped because their vertices were already a face
    size_t flipped_faces = 0;    // triangles turned to agree with their neighbours or face outward
    size_t components = 0;       // edge-connected pieces oriented
};

// Vertices at the same position are merged; of the triangles on the same three vertices (in
// either winding) the first is kept; each edge-connected piece is wound consistently (across
// edges two triangles share) and turned so that its signed volume is positive (outward, for a
// closed piece; for an open one, the side its bulk faces). Face groups follow their faces.
Mesh make_one_sided(const Mesh& mesh, OneSidedReport* report = nullptr);

}  // namespace s2d::geometry
