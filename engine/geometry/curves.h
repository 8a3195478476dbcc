#pragma once
// Smooth curves for the modelling kit: profiles of lathed parts (radius, height) and paths of
// swept parts, given by a few control points and sampled densely. Catmull-Rom splines pass
// through their control points (centripetal parametrisation, so they neither overshoot nor
// loop at uneven spacing: Yuksel, Schaefer, Keyser 2011); cubic Bezier segments give a
// designer's handles where a curve should leave a point in a chosen direction.
#include <vector>

#include <glm/glm.hpp>

namespace s2d::geometry {

// A centripetal Catmull-Rom spline through `points` (#P >= 2), sampled at `samples` (>= 2)
// points spaced evenly by arc length; the first and last samples are the end points.
std::vector<glm::vec3> catmull_rom(const std::vector<glm::vec3>& points, int samples);
std::vector<glm::vec2> catmull_rom(const std::vector<glm::vec2>& points, int samples);

// A cubic Bezier segment from p0 to p3 with handles p1 and p2, at `samples` (>= 2) evenly spaced
// parameter values.
std::vector<glm::vec3> bezier(glm::vec3 p0, glm::vec3 p1, glm::vec3 p2, glm::vec3 p3, int samples);

// `points` resampled at `samples` (>= 2) points evenly spaced along the polyline.
std::vector<glm::vec3> resample_by_length(const std::vector<glm::vec3>& points, int samples);

// Total length of a polyline.
float polyline_length(const std::vector<glm::vec3>& points);

}  // namespace s2d::geometry
