#pragma once
// Importers of models whose parts are named: glTF 2.0 (node or mesh names give the labels,
// tinygltf) and OBJ (group or object names give the labels). A name's label is the part before
// the first '.', mapped through the label mapping (project labels map to themselves). The
// generator's own files (scene extras "s2d_class", "s2d_frame") need no orientation inference.
#include <filesystem>
#include <optional>
#include <vector>

#include "database/import_labeled_off.h"
#include "engine/database/model.h"
#include <string>

namespace s2d::database {

// `c`: the class, or nullopt to take it from the file's scene extras ("s2d_class"), else
// `fallback` (the class a folder's name gives, say).
Model import_gltf_model(const std::filesystem::path& path, std::optional<ObjectClass> c, const ImportOptions& options,
                        ImportReport* report = nullptr, std::optional<ObjectClass> fallback = std::nullopt);
// `key` names the model (and its orientation override); empty: the file's stem.
Model import_obj_model(const std::filesystem::path& path, ObjectClass c, const ImportOptions& options,
                       ImportReport* report = nullptr, const std::string& key = "");

}  // namespace s2d::database
