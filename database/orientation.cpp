#include "database/orientation.h"

#include <cmath>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/geometry/obb.h"
#include "engine/io/json_file.h"

namespace s2d::database {
namespace {

// The signed coordinate axis nearest to `d`, skipping the axis of `exclude` (if not zero).
glm::vec3 snap(glm::vec3 d, glm::vec3 exclude = glm::vec3(0.0f)) {
    int best = -1;
    float best_abs = -1.0f;
    for (int i = 0; i < 3; ++i) {
        if (exclude[i] != 0.0f) continue;
        if (std::abs(d[i]) > best_abs) {
            best_abs = std::abs(d[i]);
            best = i;
        }
    }
    glm::vec3 axis(0.0f);
    axis[best] = d[best] >= 0.0f ? 1.0f : -1.0f;
    return axis;
}

struct LabelStats {
    glm::dvec3 sum{0.0};
    double area = 0.0;
    glm::vec3 centroid() const { return glm::vec3(sum / area); }
};

}  // namespace

glm::mat3 rotation_from_frame(const AxisFrame& f) {
    glm::vec3 right = glm::cross(f.up, f.front);
    // glm is column-major: the rows of the rotation are right, up, front.
    return glm::transpose(glm::mat3(right, f.up, f.front));
}

std::optional<glm::vec3> parse_signed_axis(const std::string& s) {
    if (s.size() != 2 || (s[0] != '+' && s[0] != '-')) return std::nullopt;
    int axis = s[1] == 'x' ? 0 : s[1] == 'y' ? 1 : s[1] == 'z' ? 2 : -1;
    if (axis < 0) return std::nullopt;
    glm::vec3 v(0.0f);
    v[axis] = s[0] == '+' ? 1.0f : -1.0f;
    return v;
}

AxisFrame infer_frame(const geometry::Mesh& mesh, const std::vector<std::string>& face_labels, ObjectClass c) {
    std::map<std::string, LabelStats> stats;
    for (size_t i = 0; i < mesh.faces.size(); ++i) {
        const glm::uvec3& t = mesh.faces[i];
        glm::dvec3 a = mesh.positions[t.x], b = mesh.positions[t.y], cc = mesh.positions[t.z];
        double area = 0.5 * glm::length(glm::cross(b - a, cc - a));
        LabelStats& s = stats[face_labels[i]];
        s.sum += area * (a + b + cc) / 3.0;
        s.area += area;
    }
    auto has = [&](const char* l) { return stats.count(l) && stats[l].area > 0.0; };
    auto at = [&](const char* l) { return stats[l].centroid(); };

    AxisFrame f;
    std::optional<glm::vec3> up_dir, front_dir;
    switch (c) {
        case ObjectClass::Chair:
            if (has("legs") && has("back"))
                up_dir = at("back") - at("legs");
            else if (has("seat") && has("back"))
                up_dir = at("back") - at("seat");
            if (has("seat") && has("back")) front_dir = at("seat") - at("back");
            break;
        case ObjectClass::Table:
            if (has("legs") && has("top")) up_dir = at("top") - at("legs");
            break;
        case ObjectClass::Airplane:
            if (has("fuselage")) {
                // The fuselage's long axis is the front-back axis; the nose points away from the
                // tail; up is where the fin sits, across that axis.
                std::vector<glm::vec3> pts;
                for (size_t i = 0; i < mesh.faces.size(); ++i)
                    if (face_labels[i] == "fuselage") pts.push_back(mesh.positions[mesh.faces[i].x]);
                glm::vec3 along = glm::abs(snap(geometry::fit_obb(pts).axes[0]));
                const char* tail = has("horizontal_tail") ? "horizontal_tail"
                                   : has("vertical_tail") ? "vertical_tail"
                                                          : nullptr;
                if (tail) {
                    glm::vec3 nose = at("fuselage") - at(tail);
                    f.front = glm::dot(nose, along) >= 0.0f ? along : -along;
                } else {
                    f.front = along;
                }
                if (has("vertical_tail")) {
                    glm::vec3 fin = at("vertical_tail") - at("fuselage");
                    up_dir = fin - glm::dot(fin, f.front) * f.front;
                } else if (has("wings")) {
                    std::vector<glm::vec3> wing;
                    for (size_t i = 0; i < mesh.faces.size(); ++i)
                        if (face_labels[i] == "wings") wing.push_back(mesh.positions[mesh.faces[i].x]);
                    up_dir = glm::abs(geometry::fit_obb(wing).axes[2]);
                }
                if (up_dir) {
                    f.up = snap(*up_dir, f.front);
                    return f;
                }
            }
            break;
        case ObjectClass::Bird:
            if (has("legs") && has("body")) up_dir = at("body") - at("legs");
            if (has("body") && has("head"))
                front_dir = at("head") - at("body");
            else if (has("body") && has("tail"))
                front_dir = at("body") - at("tail");
            break;
        case ObjectClass::Vase:
            if (has("base") && (has("neck") || has("body")))
                up_dir = at(has("neck") ? "neck" : "body") - at("base");
            else if (has("body") && has("neck"))
                up_dir = at("neck") - at("body");
            if (has("body") && has("handle")) front_dir = at("handle") - at("body");
            break;
        case ObjectClass::Lamp:
            if (has("base") && has("shade")) up_dir = at("shade") - at("base");
            break;
    }
    if (up_dir)
        f.up = snap(*up_dir);
    else if (c == ObjectClass::Bird && has("wings")) {
        // Birds without legs: the wings spread flat, so up is the wings' thinnest direction.
        // Its sign cannot be told from the wings alone; keep the source's positive sense.
        std::vector<glm::vec3> pts;
        for (size_t i = 0; i < mesh.faces.size(); ++i)
            if (face_labels[i] == "wings") pts.push_back(mesh.positions[mesh.faces[i].x]);
        glm::vec3 thin = geometry::fit_obb(pts).axes[2];
        f.up = glm::abs(snap(thin));
    }
    // Otherwise up stays +y: the most common convention of the collections seen.
    if (front_dir)
        f.front = snap(*front_dir, f.up);
    else
        f.front = snap(glm::vec3(0.0f, 0.0f, 1.0f) + glm::vec3(0.001f, 0.0f, 0.0f), f.up);
    return f;
}

OrientationOverrides read_orientation_overrides(const std::filesystem::path& path) {
    const std::string name = path.string();
    nlohmann::json j = io::read_json_file(path);
    if (!j.is_object())
        throw std::runtime_error(
            name + ": expected an object of models, {\"Table/145\": {\"up\": \"-z\", \"front\": \"+x\"}}");
    OrientationOverrides out;
    for (auto& [model, entry] : j.items()) {
        AxisFrame f;
        const nlohmann::json& fields = entry;  // (clang 14 cannot capture a structured binding)
        auto axis = [&fields](const char* key) -> std::optional<glm::vec3> {
            if (!fields.is_object() || !fields.contains(key) || !fields[key].is_string()) return std::nullopt;
            return parse_signed_axis(fields[key].get<std::string>());
        };
        auto up = axis("up");
        auto front = axis("front");
        if (!up || !front) throw std::runtime_error(name + ": " + model + " needs \"up\" and \"front\" as +x, -y, ...");
        if (glm::dot(*up, *front) != 0.0f)
            throw std::runtime_error(name + ": " + model + ": up and front must differ in axis");
        f.up = *up;
        f.front = *front;
        out[model] = f;
    }
    return out;
}

}  // namespace s2d::database
