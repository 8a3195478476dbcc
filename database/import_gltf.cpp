#include "database/import_gltf.h"

#include <algorithm>
#include <stdexcept>

#include "database/generator.h"
#include "engine/geometry/gltf_io.h"
#include "engine/geometry/mesh_io.h"

namespace s2d::database {
namespace {

// The project label for a node or group name in class c.
std::string label_for(const std::string& name, ObjectClass c, const ImportOptions& options, const std::string& file) {
    std::string base = label_of_node(name);
    const auto& labels = class_labels(c);
    if (std::find(labels.begin(), labels.end(), base) != labels.end()) return base;
    if (auto mapped = options.mapping.map(c, base)) return *mapped;
    throw std::runtime_error(file + ": part name '" + name + "' gives label '" + base + "', which is no " +
                             class_name(c) + " label and has no mapping");
}

Model finish(geometry::Mesh mesh, std::vector<std::string> labels, ObjectClass c, const std::string& key,
             const std::string& file, bool oriented, const ImportOptions& options) {
    AxisFrame frame;
    auto ov = options.overrides.find(key);
    if (ov != options.overrides.end())
        frame = ov->second;
    else if (!oriented)
        frame = infer_frame(mesh, labels, c);
    glm::mat3 rotation = rotation_from_frame(frame);
    float scale = normalize_into_frame(mesh, rotation);
    Model m = cut_into_parts(mesh, labels, c, key, file, options.analysis);
    m.orientation = rotation;
    m.scale = scale;
    return m;
}

// A string field of a scene's extras, or "" when absent or not a string (the file is a user's).
std::string string_extra(const nlohmann::json& extras, const char* key) {
    auto it = extras.find(key);
    return it != extras.end() && it->is_string() ? it->get<std::string>() : std::string();
}

}  // namespace

Model import_gltf_model(const std::filesystem::path& path, std::optional<ObjectClass> c, const ImportOptions& options,
                        ImportReport* report, std::optional<ObjectClass> fallback) {
    const std::string file = path.string();
    geometry::GltfScene scene = geometry::read_gltf(path);
    if (!c) {
        std::string name = string_extra(scene.extras, "s2d_class");
        c = name.empty() ? fallback : parse_class(name);
        if (!c && name.empty())
            throw std::runtime_error(
                file + ": no class given and the scene names none (extras.s2d_class); name it with --class");
        if (!c)
            throw std::runtime_error(file + ": the scene's class '" + name + "' (extras.s2d_class) is no s2d class");
    }
    if (scene.nodes.empty()) throw std::runtime_error(file + ": no nodes with meshes");
    geometry::Mesh mesh;
    std::vector<std::string> labels;
    for (size_t i = 0; i < scene.nodes.size(); ++i) {
        const geometry::NamedMesh& n = scene.nodes[i];
        if (n.name.empty())
            throw std::runtime_error(file + ": node " + std::to_string(i) +
                                     " has no name, so no label (name it after its part)");
        std::string label = label_for(n.name, *c, options, file);
        geometry::append(mesh, n.mesh);
        labels.resize(mesh.faces.size(), label);
    }
    if (report && string_extra(scene.extras, "s2d_frame") != "y-up z-front")
        report->warnings.push_back(file + ": orientation inferred from the parts (no s2d_frame in the scene extras)");
    std::string key = path.stem().string();
    return finish(std::move(mesh), std::move(labels), *c, key, file,
                  string_extra(scene.extras, "s2d_frame") == "y-up z-front", options);
}

Model import_obj_model(const std::filesystem::path& path, ObjectClass c, const ImportOptions& options, ImportReport*,
                       const std::string& key) {
    const std::string file = path.string();
    geometry::Mesh mesh = geometry::read_obj(path);
    if (mesh.group_names.empty())
        throw std::runtime_error(file + ": has no groups ('g' or 'o' lines), so no part labels");
    std::vector<std::string> labels(mesh.faces.size());
    std::vector<std::string> group_labels;
    for (const std::string& g : mesh.group_names) group_labels.push_back(g == "default" ? "" : g);
    for (size_t f = 0; f < mesh.faces.size(); ++f) {
        const std::string& g = group_labels[mesh.face_groups[f]];
        if (g.empty()) throw std::runtime_error(file + ": faces before the first group have no label");
        labels[f] = label_for(g, c, options, file);
    }
    return finish(std::move(mesh), std::move(labels), c, key.empty() ? path.stem().string() : key, file, false,
                  options);
}

}  // namespace s2d::database
