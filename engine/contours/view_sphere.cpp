#include "engine/contours/view_sphere.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace s2d::contours {

std::vector<glm::vec3> fibonacci_directions(int count) {
    const double golden_angle = std::numbers::pi * (3.0 - std::sqrt(5.0));
    std::vector<glm::vec3> dirs;
    dirs.reserve(size_t(count));
    for (int i = 0; i < count; ++i) {
        double y = 1.0 - (2.0 * i + 1.0) / count;
        double r = std::sqrt(std::max(0.0, 1.0 - y * y));
        double a = golden_angle * i;
        dirs.push_back(glm::vec3(float(r * std::sin(a)), float(y), float(r * std::cos(a))));
    }
    return dirs;
}

ViewFrame view_frame(glm::vec3 toward_camera) {
    float len = glm::length(toward_camera);
    if (!(len > 0.0f)) throw std::invalid_argument("view direction must not be zero");
    ViewFrame f;
    f.toward_camera = toward_camera / len;
    const glm::vec3 world_up(0.0f, 1.0f, 0.0f);
    const float pole_cos = std::cos(glm::radians(1.0f));
    float along = glm::dot(world_up, f.toward_camera);
    glm::vec3 up;
    if (std::abs(along) >= pole_cos) {
        up = along > 0.0f ? glm::vec3(0.0f, 0.0f, -1.0f) : glm::vec3(0.0f, 0.0f, 1.0f);
        up = up - glm::dot(up, f.toward_camera) * f.toward_camera;
    } else {
        up = world_up - along * f.toward_camera;
    }
    f.up = glm::normalize(up);
    f.right = glm::normalize(glm::cross(f.up, f.toward_camera));
    return f;
}

glm::vec3 direction_from_angles(float azimuth_deg, float elevation_deg) {
    float az = glm::radians(azimuth_deg), el = glm::radians(elevation_deg);
    return {std::cos(el) * std::sin(az), std::sin(el), std::cos(el) * std::cos(az)};
}

ViewSphere::ViewSphere(int count) {
    if (count < 1) throw std::invalid_argument("the view sphere needs at least one view");
    for (const glm::vec3& d : fibonacci_directions(count)) frames_.push_back(view_frame(d));
}

int ViewSphere::nearest(glm::vec3 direction) const {
    int best = 0;
    float best_dot = -2.0f;
    glm::vec3 d = glm::normalize(direction);
    for (int i = 0; i < size(); ++i) {
        float dot = glm::dot(d, frames_[size_t(i)].toward_camera);
        if (dot > best_dot) {
            best_dot = dot;
            best = i;
        }
    }
    return best;
}

float ViewSphere::max_angular_gap_deg(int probes) const {
    float worst_cos = 1.0f;
    for (const glm::vec3& p : fibonacci_directions(probes)) {
        float best = -1.0f;
        for (const ViewFrame& f : frames_) best = std::max(best, glm::dot(p, f.toward_camera));
        worst_cos = std::min(worst_cos, best);
    }
    return glm::degrees(std::acos(std::clamp(worst_cos, -1.0f, 1.0f)));
}

}  // namespace s2d::contours
