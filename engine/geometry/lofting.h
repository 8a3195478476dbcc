#pragma once
// The modelling kit's surfaces: lofts through cross-section rings, sweeps of a section along a
// path, lathed shells, and slabs with rounded edges. Every mesh comes back closed (each edge in
// exactly two faces) and wound outward, so the generator's parts are watertight by construction.
#include <functional>
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"
#include "engine/geometry/sections.h"

namespace s2d::geometry {

using Ring = std::vector<glm::vec3>;

// A closed surface through `rings` (#R >= 2, each of the same count >= 3, in order along the
// surface). An end ring shrunk to a point becomes one apex vertex (a nose, a tip); an end ring of
// positive size is closed by a cap of `cap_rings` concentric rings round its centroid (more
// rings when the cap is to be bent afterwards). Inner rings must not be points. `loop` joins
// the last ring back to the first instead (a torus-like tube) and ignores caps.
Mesh loft(const std::vector<Ring>& rings, int cap_rings = 1, bool loop = false);

// How a sweep's section changes along the path, as functions of t in [0,1] from start to end:
// `scale` multiplies the section's x and y (a taper, a turned leg's bulges), `twist` turns it
// (radians). Either may be empty.
struct SweepShape {
    std::function<glm::vec2(float)> scale;
    std::function<float(float)> twist;
};

// `section` swept along `path` (#P >= 2 points), its x along the path's normal and y along the
// binormal, the frames carried by rotation-minimising transport (Wang et al. 2008, double
// reflection) from a first normal as near `up` as the first tangent allows. Ends are capped;
// an end the shape scales to zero is a point.
Mesh sweep(const std::vector<glm::vec3>& path, const Section& section, const SweepShape& shape = {},
           glm::vec3 up = {0, 1, 0}, int cap_rings = 1);

// A round tube of `radius` along `path` (a rail, a stretcher, a bent frame): sweep of a circle.
Mesh tube(const std::vector<glm::vec3>& path, float radius, int sides = 12);

// A surface of revolution about the y axis whose profile (radius, height) is a closed loop (a
// ring, a tyre, the wall of an open tube).
Mesh make_revolution_loop(const std::vector<glm::vec2>& loop, int segments);

// A thin-walled body of revolution about y: `outer` (radius, height) from bottom to top is its
// outside, the inside runs `thickness` within it, and the rim (and the bottom rim, when the
// profile does not start on the axis: an open tube) is rounded. A bowl, a lamp shade, a mouth.
Mesh make_shell_of_revolution(const std::vector<glm::vec2>& outer, float thickness, int segments);

// A slab between heights y0 < y1 whose outline seen from above (x, z; any winding) is
// `outline`, its edges rounded by a quarter circle of `bevel` radius (clamped to half the
// thickness) in `bevel_steps` steps; 0 gives a sharp edge. A table top, a seat, a panel.
Mesh make_slab(const Section& outline, float y0, float y1, float bevel, int bevel_steps, int cap_rings = 3);

// A box from `lo` to `hi` with every edge rounded by `radius`.
Mesh make_rounded_box(glm::vec3 lo, glm::vec3 hi, float radius, int steps = 3);

// Moves every vertex by `displace(position)` (bending a panel, dishing a seat).
void displace(Mesh& mesh, const std::function<glm::vec3(glm::vec3)>& displace);

}  // namespace s2d::geometry
