#pragma once
// glTF 2.0 files (tinygltf) holding one named node per part: s2d's own models, what the
// generator writes and what the importer reads. Binary (.glb) or text (.gltf, buffers
// embedded), chosen by extension.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

struct NamedMesh {
    std::string name;
    Mesh mesh;
    nlohmann::json extras = nlohmann::json::object();  // stored as the node's extras
};

// Writes one node (and mesh) per entry, positions and indices as accessors, normals
// computed for viewers; `scene_extras` goes into the scene's extras.
void write_gltf(const std::filesystem::path& path, const std::vector<NamedMesh>& nodes,
                const nlohmann::json& scene_extras = nlohmann::json::object());

struct GltfScene {
    std::vector<NamedMesh> nodes;  // every node with a mesh, transforms applied, triangles only
    nlohmann::json extras = nlohmann::json::object();
};

// Throws std::runtime_error naming the file for files tinygltf cannot load, primitives that
// are not triangles, and missing positions; nodes without names are named "" (callers decide).
GltfScene read_gltf(const std::filesystem::path& path);

}  // namespace s2d::geometry
