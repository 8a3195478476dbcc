#pragma once
// Part stitching (paper, "Part stitching"). Where two parts met smoothly in the source model
// (the connectors, the parts' surface near their contact points, have boxes of similar size
// across the contact: a back as wide as the seat where it joins it), the part is scaled along
// those directions so that it meets its new neighbour just as smoothly; otherwise it is left
// as placed. Then open borders that lie against a neighbour's open border (parts cut out of a
// single mesh, Labeled PSB) are sewn: each border vertex close to the neighbour's border moves
// onto its nearest border vertex, closing the seam. (Sharf et al. 2006 also re-mesh the seam
// band; s2d only welds the borders, which closes the gaps without new triangles.)
#include <vector>

#include "engine/assembly/part_transform.h"
#include "engine/geometry/mesh.h"

namespace s2d::assembly {

struct StitchParams {
    float connector_radius = 0.05f;  // model units (a model's diagonal is 1)
    float smooth_ratio = 1.25f;      // connector sizes within this factor count as smooth
    float max_scale = 2.0f;          // the smoothness scaling stays within [1/max, max]
    float seam_distance = 0.02f;     // border vertices this close are sewn (model units)
};

struct Connector {
    Box box;
    int vertices = 0;
};
// The vertices of `mesh` within `radius` of any of `points`.
Connector connector(const geometry::Mesh& mesh, const std::vector<glm::vec3>& points, float radius);

// The scaling (about the part's connector) that keeps a smooth source join smooth; identity
// where the source join was not smooth. `axis_mask` receives the axes that were scaled.
PartTransform smoothness_scaling(const Connector& source_part, const Connector& source_neighbour,
                                 const Connector& placed_part, const Connector& placed_neighbour,
                                 const StitchParams& params, glm::bvec3* axis_mask = nullptr);

// Moves `part`'s open-border vertices within `distance` of `neighbour`'s open border onto it;
// returns how many moved.
int sew_open_borders(geometry::Mesh& part, const geometry::Mesh& neighbour, float distance);

}  // namespace s2d::assembly
