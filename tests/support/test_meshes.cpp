#include "tests/support/test_meshes.h"

#include <unistd.h>

#include "database/generator.h"
#include "engine/geometry/mesh_io.h"

namespace s2d::testing {

std::optional<std::filesystem::path> datasets_dir() {
    std::filesystem::path dir(S2D_DATASETS_DIR);
    if (std::filesystem::is_directory(dir / "labeled-psb")) return dir;
    return std::nullopt;
}

std::optional<geometry::Mesh> labeled_psb(const std::string& category, int id) {
    auto dir = datasets_dir();
    if (!dir) return std::nullopt;
    return geometry::read_off(*dir / "labeled-psb" / category / (std::to_string(id) + ".off"));
}

NamedTestMesh real_chair() {
    if (std::optional<geometry::Mesh> psb = labeled_psb("Chair", 101))
        return {std::move(*psb), "Labeled PSB chair 101"};
    const database::GeneratedModel g = database::generate_model(database::ObjectClass::Chair, 0, {});
    NamedTestMesh out{{}, g.name + " (the Labeled PSB is not present)"};
    for (const geometry::NamedMesh& piece : g.pieces) geometry::append(out.mesh, piece.mesh);
    return out;
}

std::filesystem::path scratch_dir() {
    static std::filesystem::path dir = [] {
        std::filesystem::path d = std::filesystem::temp_directory_path() / ("s2d-tests-" + std::to_string(::getpid()));
        std::filesystem::remove_all(d);
        std::filesystem::create_directories(d);
        return d;
    }();
    return dir;
}

std::filesystem::path fresh_scratch_dir(const std::string& name) {
    std::filesystem::path p = scratch_dir() / name;
    std::filesystem::remove_all(p);
    std::filesystem::create_directories(p);
    return p;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const std::exception& e) {
        return e.what();
    }
    return "";
}

}  // namespace s2d::testing
