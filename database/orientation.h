#pragma once
// Upright and front orientation of a labelled model, inferred from where its labelled parts
// sit (real collections mix y-up, z-up and upside-down models): legs below the seat, the back
// behind it; the vertical tail above the fuselage, the nose away from the tail; and so on per
// class. The result is a rotation that permutes and flips the axes (the data sets are axis
// aligned), taking the source frame to +y up, +z front.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/labels.h"
#include "engine/geometry/mesh.h"

namespace s2d::database {

// Up and front as signed source axes ("+y", "-z", ...), for the override file.
struct AxisFrame {
    glm::vec3 up{0, 1, 0};
    glm::vec3 front{0, 0, 1};
};

// Rotation rows: right = up x front, up, front.
glm::mat3 rotation_from_frame(const AxisFrame& frame);

// `face_labels`: the project label of every face.
AxisFrame infer_frame(const geometry::Mesh& mesh, const std::vector<std::string>& face_labels, ObjectClass c);

// Per-model corrections where inference is wrong: {"Table/145": {"up": "-z", "front": "+x"}}.
using OrientationOverrides = std::map<std::string, AxisFrame>;
OrientationOverrides read_orientation_overrides(const std::filesystem::path& path);

// "+x" .. "-z" -> unit axis; nullopt otherwise.
std::optional<glm::vec3> parse_signed_axis(const std::string& s);

}  // namespace s2d::database
