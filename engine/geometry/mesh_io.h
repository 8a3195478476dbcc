#pragma once
// Readers for OFF and Wavefront OBJ meshes. Polygons are triangulated as fans.
//
// Untrusted input: every problem (empty file, wrong counts, indices out of range or negative,
// NaN or infinite coordinates, tokens that are no numbers, degenerate faces, zero total area)
// throws MeshError whose message names the file and line.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include "engine/geometry/mesh.h"

namespace s2d::geometry {

class MeshError : public std::runtime_error {
public:
    MeshError(const std::string& file, size_t line, const std::string& what);
    const std::string& file() const { return file_; }
    size_t line() const { return line_; }

private:
    std::string file_;
    size_t line_;
};

struct MeshReadOptions {
    // Drop faces with repeated vertices or zero area (with a warning) instead of failing.
    // Real scans and benchmark meshes have a few; hand-made files should not.
    bool allow_degenerate = false;
};

struct MeshReadReport {
    std::vector<std::string> warnings;  // "file:line: text"
    size_t polygons = 0;                // faces as written, before triangulation
};

Mesh read_off(const std::filesystem::path& path, const MeshReadOptions& options = {}, MeshReadReport* report = nullptr);
// OBJ groups ("g") and objects ("o") become face groups.
Mesh read_obj(const std::filesystem::path& path, const MeshReadOptions& options = {}, MeshReadReport* report = nullptr);
// Chooses the reader by extension (.off, .obj; case-insensitive).
Mesh read_mesh(const std::filesystem::path& path, const MeshReadOptions& options = {},
               MeshReadReport* report = nullptr);

// Writes an OBJ with one "g" per face group, atomically (io::write_file_atomically; its
// io::FileError names the file when it cannot).
void write_obj(const std::filesystem::path& path, const Mesh& mesh);

}  // namespace s2d::geometry
