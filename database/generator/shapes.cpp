#include "database/generator/shapes.h"

#include <algorithm>
#include <cmath>

#include <glm/gtc/matrix_transform.hpp>

#include "engine/geometry/primitives.h"

namespace s2d::database::shapes {

Dice::Dice(uint64_t seed, ObjectClass c, int index)
    : rng(seed * 1000003u + uint64_t(c) * 7919u + uint64_t(index) * 104729u) {}

std::string choose(Dice& d, const std::string& family_choice, const std::vector<std::string>& options,
                   double coherence) {
    if (d.chance(coherence)) return family_choice;
    return options[size_t(d.pick(int(options.size())))];
}

void add(GeneratedModel& g, const std::string& name, Mesh m, const std::string& variant) {
    geometry::NamedMesh n;
    n.name = name;
    n.mesh = std::move(m);
    n.extras = {{"label", label_of_node(name)}, {"variant", variant}};
    g.pieces.push_back(std::move(n));
}

void add_mirrored_pair(GeneratedModel& g, const std::string& label, const Mesh& right, const std::string& variant) {
    add(g, label + ".right", right, variant);
    add(g, label + ".left", mirrored_x(right), variant);
}

Mesh mirrored_x(Mesh m) {
    geometry::apply(m, glm::scale(glm::mat4(1.0f), vec3(-1.0f, 1.0f, 1.0f)));
    return m;
}

Mesh stood_between(Mesh m, vec3 a, vec3 b) {
    vec3 dir = glm::normalize(b - a), y(0, 1, 0);
    glm::mat4 turn(1.0f);
    float c = glm::dot(y, dir);
    vec3 axis = glm::cross(y, dir);
    if (glm::length(axis) > 1e-6f)
        turn = glm::rotate(glm::mat4(1.0f), std::acos(std::clamp(c, -1.0f, 1.0f)), glm::normalize(axis));
    else if (c < 0.0f)
        turn = glm::rotate(glm::mat4(1.0f), glm::pi<float>(), vec3(1, 0, 0));
    geometry::apply(m, glm::translate(glm::mat4(1.0f), a) * turn);
    return m;
}

Mesh translated(Mesh m, vec3 by) {
    for (vec3& p : m.positions) p += by;
    return m;
}

Mesh joined(const std::vector<Mesh>& meshes) {
    Mesh out;
    for (const Mesh& m : meshes) geometry::append(out, m);
    return out;
}

float bump(float t, float centre, float width) {
    float u = (t - centre) / width;
    return std::exp(-u * u);
}

Mesh turned_between(vec3 a, vec3 b, float r, const std::function<float(float)>& radius, int rows, int sides) {
    float length = glm::distance(a, b);
    std::vector<vec2> profile;
    for (int i = 0; i <= rows; ++i) {
        float t = float(i) / float(rows);
        profile.push_back({std::max(r * radius(t), 1e-4f), length * t});
    }
    Mesh m = geometry::make_revolution(profile, sides);
    geometry::orient_outward(m);
    return stood_between(std::move(m), a, b);
}

Mesh square_rod(vec3 a, vec3 b, float hx, float hy, float corner, float taper, vec3 up) {
    geometry::Section s = geometry::rounded_rect_section(hx, hy, corner, 3);
    geometry::SweepShape shape;
    if (taper != 1.0f) shape.scale = [taper](float t) { return vec2(1.0f + (taper - 1.0f) * t); };
    return geometry::sweep({a, glm::mix(a, b, 0.5f), b}, s, shape, up);
}

std::vector<vec3> filleted(const std::vector<vec3>& corners, float radius, int steps) {
    if (corners.size() < 3) return corners;
    std::vector<vec3> out{corners.front()};
    for (size_t i = 1; i + 1 < corners.size(); ++i) {
        vec3 p = corners[i], in = corners[i - 1] - p, on = corners[i + 1] - p;
        float r = std::min({radius, 0.45f * glm::length(in), 0.45f * glm::length(on)});
        vec3 a = p + r * glm::normalize(in), c = p + r * glm::normalize(on);
        // A quadratic Bezier from a to c with p as its handle: tangent to both sides.
        for (int k = 0; k <= steps; ++k) {
            float t = float(k) / float(steps), u = 1.0f - t;
            out.push_back(u * u * a + 2.0f * u * t * p + t * t * c);
        }
    }
    out.push_back(corners.back());
    return out;
}

}  // namespace s2d::database::shapes
