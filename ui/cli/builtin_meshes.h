#pragma once
// Meshes the tool can draw without any file: "builtin:sphere", "builtin:torus",
// "builtin:vase". They make the README's first command work on a bare machine.
#include <optional>
#include <string>
#include <vector>

#include "engine/geometry/mesh.h"

namespace s2d::cli {

// The mesh named by `spec` when it starts with "builtin:"; nullopt otherwise.
// Throws std::invalid_argument for an unknown builtin name.
std::optional<geometry::Mesh> builtin_mesh(const std::string& spec);
std::vector<std::string> builtin_names();

}  // namespace s2d::cli
