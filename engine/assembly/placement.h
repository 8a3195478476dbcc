#pragma once
// Context-aware placement (paper, "Context-aware part placement"), rules R1-R3.
//
// R1, insertion ratios. For a part p and its source neighbour q, along each axis of the class
// frame: when p's extent pokes out of q's on one side, the ratio is the penetration dx of p
// into q over p's own extent x (dx/x), and p is placed on the same side of q' with the same
// ratio; when one extent holds the other, the offset of the centres over q's extent is kept
// instead (a back as wide as the seat stays centred on it). The boxes are the parts' boxes in
// the class frame: the OBB axes of the normalised models, in the same order for every part
// (PCA axes of two different parts need not correspond, so their ratios would not compare).
// R2, centre alignment: a self-symmetric part next to a self-symmetric placed part is moved
// so their mirror planes coincide.
// R3, inter-part symmetry: the counterpart of a mirrored pair (the second armrest) is the
// placed part reflected across the design's mirror plane.
#include <array>
#include <optional>

#include "engine/assembly/design.h"
#include "engine/geometry/symmetry.h"

namespace s2d::assembly {

enum class AxisRelation : uint8_t { Centred, Above, Below };  // p relative to q along one axis

struct InsertionRatios {
    std::array<AxisRelation, 3> relation{};
    glm::vec3 value{0.0f};  // dx/x (Above, Below) or centre offset / q's extent (Centred)
};

InsertionRatios insertion_ratios(const Box& p, const Box& q);
// Where p's box (of size `p_size`) goes against q' so that it has `ratios` with it.
glm::vec3 place_centre(const InsertionRatios& ratios, glm::vec3 p_size, const Box& q_placed);

// The design part that plays source part `q`'s role: a placed part with q's label, the one
// nearest q's position when there are several (the left armrest for the left armrest); when
// none has it, a placed part of a compatible label (database::labels_compatible: the table top
// chosen as a chair's seat plays the seat, so the back is placed and snapped against it).
std::optional<size_t> counterpart_in_design(const Design& design, const database::Model& source, int q,
                                            const std::vector<bool>& usable);

// The design's mirror plane: that of its first self-symmetric part, moved with it; else x = 0.
geometry::Plane design_plane(const Design& design, const std::vector<database::Model>& models);
// A part's mirror plane in the design (its source model's plane, moved by its transform).
geometry::Plane placed_plane(const database::Model& source, const PartTransform& t);

// R1 and R2: the transform that places `part` (already scaled by `fit`) against the placed
// parts its source neighbours correspond to. Axes no placed neighbour constrains keep the fit.
PartTransform place_part(const std::vector<database::Model>& models, const Design& design, SourcePart part,
                         const PartTransform& fit);

// R3: the mirror image of design part `placed` across `plane`.
PlacedPart mirrored_counterpart(const PlacedPart& placed, int placed_index, const database::Model& source,
                                const geometry::Plane& plane);

}  // namespace s2d::assembly
