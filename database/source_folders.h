#pragma once
// Looking into source folders: files by extension, subfolders, the class a folder's name speaks
// of, units found a level or two down, an account of what a folder holds (for errors), and the
// model names s2d gives files.
#include <filesystem>
#include <functional>
#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

#include "engine/database/labels.h"

namespace s2d::database {

// The folder's regular files with one of `extensions` (lower case, with the dot; matched in any
// case), sorted.
std::vector<std::filesystem::path> files_with(const std::filesystem::path& dir,
                                              std::initializer_list<const char*> extensions);
std::vector<std::filesystem::path> subfolders(const std::filesystem::path& dir);

// The class a folder's name speaks of: any word of it, singular or plural ("Large-Chairs",
// "coseg-chairs-sample", "tables", "Airplane").
std::optional<ObjectClass> class_in_name(const std::string& name);
// The class of a unit folder: asked for, else its own name or an ancestor's up to the source.
std::optional<ObjectClass> class_of(const std::filesystem::path& dir, const std::filesystem::path& root,
                                    std::optional<ObjectClass> asked);

// The folder and up to two levels below it, breadth first, for units a predicate accepts.
std::vector<std::filesystem::path> find_units(const std::filesystem::path& root,
                                              const std::function<bool(const std::filesystem::path&)>& accept);

// A short account of a folder's contents, for the error that says it is no source.
std::string contents_of(const std::filesystem::path& dir);

// A model's name (and key for orientation overrides): the source folder's name and the file's
// place in it, e.g. "Large-Chairs/shapes/12".
std::string model_key(const std::filesystem::path& root, const std::filesystem::path& file);

}  // namespace s2d::database
