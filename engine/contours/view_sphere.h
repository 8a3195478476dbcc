#pragma once
// The view directions contours are precomputed from (the paper: 169 positions uniformly
// sampled on the view sphere).
//
// Scheme: a spherical Fibonacci lattice about the +y (up) axis. View i has height
// y_i = 1 - (2i + 1)/N and azimuth i * golden angle, measured from +z toward +x; it is the
// direction from the object's centre toward the camera. The lattice spreads N points with
// near-equal area per point and no clustering at the poles.
//
// Image up: the world up (+y) projected onto the image plane. Within 1 degree of the poles
// that projection vanishes, so there "up" is -z when looking down from above and +z when
// looking up from below: the front (+z) of an upright object stays at the bottom of a top
// view, as in a plan drawing. Image right = up x toward_camera.
#include <vector>

#include <glm/glm.hpp>

namespace s2d::contours {

struct ViewFrame {
    glm::vec3 toward_camera;  // unit
    glm::vec3 right;          // unit, image +x
    glm::vec3 up;             // unit, image up
};

// The frame of a view toward `toward_camera` (need not be unit length, must not be zero).
ViewFrame view_frame(glm::vec3 toward_camera);

// View from azimuth and elevation in degrees: azimuth from +z toward +x, elevation above
// the xz plane. (0, 0) looks at the front of an upright object.
glm::vec3 direction_from_angles(float azimuth_deg, float elevation_deg);

class ViewSphere {
public:
    explicit ViewSphere(int count = 169);

    int size() const { return int(frames_.size()); }
    const ViewFrame& operator[](int i) const { return frames_[size_t(i)]; }
    const std::vector<ViewFrame>& frames() const { return frames_; }

    // Index of the view whose direction is nearest (largest dot product) to `direction`.
    int nearest(glm::vec3 direction) const;

    // Largest angle in degrees from any direction on the sphere to its nearest view, measured
    // on a dense lattice of `probes` directions.
    float max_angular_gap_deg(int probes = 200000) const;

private:
    std::vector<ViewFrame> frames_;
};

// Just the Fibonacci-lattice directions (used for probing too).
std::vector<glm::vec3> fibonacci_directions(int count);

}  // namespace s2d::contours
