#pragma once
// Cutting meshes apart: a face subset as its own mesh, and connected components.
#include <vector>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

// The faces listed (indices into mesh.faces) as a mesh of their own, vertices renumbered in
// order of first use; `original_vertex`, when given, receives each new vertex's old index.
Mesh extract_faces(const Mesh& mesh, const std::vector<uint32_t>& faces,
                   std::vector<uint32_t>* original_vertex = nullptr);

// Faces grouped into components connected through shared vertices, each list ascending;
// components ordered by their first face.
std::vector<std::vector<uint32_t>> connected_components(const Mesh& mesh);

// Applies a rotation (and translation) to every position.
void transform(Mesh& mesh, const glm::mat3& rotation, glm::vec3 translation = glm::vec3(0.0f));

}  // namespace s2d::geometry
