#pragma once
// Meshes the tests share: analytic surfaces, and real models from ../shared/datasets when
// that folder is present (tests that need them skip otherwise).
#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "engine/geometry/mesh.h"

namespace s2d::testing {

// The datasets folder configured at build time (S2D_DATASETS_DIR), or nullopt when missing.
std::optional<std::filesystem::path> datasets_dir();

// A Labeled PSB model, e.g. labeled_psb("Chair", 101); nullopt when the data is missing.
std::optional<geometry::Mesh> labeled_psb(const std::string& category, int id);

// A real chair to draw: the Labeled PSB's chair 101 when the data is present, else the default
// collection's first generated chair (a model of real proportions, never an analytic stand-in).
// `name` says which, for the test's output.
struct NamedTestMesh {
    geometry::Mesh mesh;
    std::string name;
};
NamedTestMesh real_chair();

// A scratch folder for this test program, emptied at first use.
std::filesystem::path scratch_dir();
// scratch_dir() / name, emptied now.
std::filesystem::path fresh_scratch_dir(const std::string& name);

// The message of what `f` throws, or "" when it throws nothing.
std::string error_of(const std::function<void()>& f);

}  // namespace s2d::testing
