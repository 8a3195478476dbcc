#pragma once
// What every class's shape program shares: the model's dice, the family rule for a part's
// variant, and placing modelling-kit surfaces (engine/geometry/lofting.h) in the model frame
// (+y up, +z front, mirror plane x = 0, metres).
#include <cstdint>
#include <functional>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "database/generator.h"
#include "engine/geometry/curves.h"
#include "engine/geometry/lofting.h"
#include "engine/geometry/primitives.h"

namespace s2d::database::shapes {

inline constexpr float kPi = std::numbers::pi_v<float>;

using geometry::Mesh;
using glm::vec2;
using glm::vec3;
// The kit's curves, spelled as the shape programs use them.
using geometry::bezier;
using geometry::catmull_rom;
using geometry::resample_by_length;

// Per-model random source: the collection seed, the class and the index decide everything.
struct Dice {
    std::mt19937_64 rng;
    Dice(uint64_t seed, ObjectClass c, int index);
    float uniform(float a, float b) { return std::uniform_real_distribution<float>(a, b)(rng); }
    int pick(int n) { return std::uniform_int_distribution<int>(0, n - 1)(rng); }
    bool chance(double p) { return std::uniform_real_distribution<double>(0.0, 1.0)(rng) < p; }
    template <class T>
    const T& one_of(const std::vector<T>& options) {
        return options[size_t(pick(int(options.size())))];
    }
};

// A part's variant: the family's choice with probability `coherence`, else any of `options`
// (the family's own choice among them).
std::string choose(Dice& d, const std::string& family_choice, const std::vector<std::string>& options,
                   double coherence);

// Adds a piece named "label" or "label.side" (label_of_node reads the label back), recording
// its variant.
void add(GeneratedModel& g, const std::string& name, Mesh m, const std::string& variant);
// Adds the piece at +x as "label.right" and its mirror image as "label.left".
void add_mirrored_pair(GeneratedModel& g, const std::string& label, const Mesh& right, const std::string& variant);

Mesh mirrored_x(Mesh m);
// The mesh with its own +y axis turned onto the direction from a to b and its origin moved to
// a: a lathed or swept part built upright, stood along any segment.
Mesh stood_between(Mesh m, vec3 a, vec3 b);
Mesh translated(Mesh m, vec3 by);
// Several meshes as one (the pieces of one part: a set of legs, a frame).
Mesh joined(const std::vector<Mesh>& meshes);

// A lathed rod from a to b whose radius along it is `radius(t)` times `r` (t from 0 at a to
// 1 at b), `rows` profile rows and `sides` around: turned legs, spindles, columns, nacelles.
Mesh turned_between(vec3 a, vec3 b, float r, const std::function<float(float)>& radius, int rows = 24, int sides = 14);
// A smooth bump of height 1 at t = centre, `width` wide: the beads and vases of a turning.
float bump(float t, float centre, float width);
// A rod from a to b with a rounded-rectangle section (half sides hx, hy, corner radius),
// tapering linearly to `taper` of its size at b.
Mesh square_rod(vec3 a, vec3 b, float hx, float hy, float corner, float taper = 1.0f, vec3 up = {0, 0, 1});

// A polyline with each inner corner rounded by a circular-looking fillet of `radius` (bent tube
// frames), `steps` points a fillet.
std::vector<vec3> filleted(const std::vector<vec3>& corners, float radius, int steps = 6);

}  // namespace s2d::database::shapes
