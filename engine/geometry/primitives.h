#pragma once
// Closed (or explicitly open) analytic meshes: test surfaces with known curvature, and the
// building blocks of the procedural part generator. All faces wind counter-clockwise seen from
// outside, so normals point outward.
#include <vector>

#include <glm/glm.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

// Icosahedron subdivided `subdivisions` times, projected onto the sphere: 10*4^s+2 vertices.
Mesh make_icosphere(float radius, int subdivisions);

// Torus about the y axis: tube radius `minor` around a circle of radius `major` in the xz plane.
Mesh make_torus(float major, float minor, int major_segments, int minor_segments);

// Cylinder about the y axis from y = -height/2 to height/2; open at both ends unless `capped`.
Mesh make_cylinder(float radius, float height, int segments, int rings, bool capped);

// Surface of revolution about the y axis of the profile (radius, y) pairs, from bottom to top;
// ends with radius > 0 are closed by flat caps, ends with radius 0 meet in one apex vertex.
Mesh make_revolution(const std::vector<glm::vec2>& profile, int segments);

// Axis-aligned box from `lo` to `hi`, each face split into n x n quads.
Mesh make_box(glm::vec3 lo, glm::vec3 hi, int n);

// Hexahedron with the 8 corners given as in make_box (index bit 0: +x side, bit 1: +y side,
// bit 2: +z side), each face split into n x n quads. Corners must keep that topology (a
// sheared or tapered box, a wing planform with thickness).
Mesh make_hexahedron(const glm::vec3 corners[8], int n);

// Capped cylinder of `radius` from point a to point b.
Mesh make_cylinder_between(glm::vec3 a, glm::vec3 b, float radius, int segments, int rings);

// Ellipsoid about `center` with semi-axes `radii` (an icosphere stretched).
Mesh make_ellipsoid(glm::vec3 center, glm::vec3 radii, int subdivisions);

// Applies an affine transform to every position (and flips faces when it mirrors).
void apply(Mesh& mesh, const glm::mat4& transform);

}  // namespace s2d::geometry
