#include "database/import_labeled_off.h"

#include <algorithm>
#include <charconv>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include "engine/geometry/mesh_io.h"
#include "engine/geometry/sampling.h"

#include <glm/gtc/constants.hpp>
#include "engine/io/atomic_file.h"

namespace s2d::database {

std::vector<std::string> read_psb_labels(const std::filesystem::path& path, size_t face_count) {
    const std::string name = path.string();
    std::istringstream in(io::read_text_file(path));
    std::vector<std::string> labels(face_count);
    std::vector<size_t> labelled_at(face_count, 0);
    std::string label_line, faces_line;
    size_t line = 0;
    while (std::getline(in, label_line)) {
        ++line;
        if (label_line.find_first_not_of(" \t\r") == std::string::npos) continue;
        std::string label = label_line.substr(0, label_line.find_last_not_of(" \t\r") + 1);
        if (!std::getline(in, faces_line))
            throw geometry::MeshError(name, line, "label '" + label + "' has no line of face indices");
        ++line;
        std::istringstream faces(faces_line);
        std::string token;
        while (faces >> token) {
            long long f = 0;
            auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), f);
            if (ec != std::errc() || ptr != token.data() + token.size())
                throw geometry::MeshError(name, line, "expected a face index, found '" + token + "'");
            if (f < 1 || size_t(f) > face_count)
                throw geometry::MeshError(name, line,
                                          "face " + std::to_string(f) + " does not exist (the mesh has " +
                                              std::to_string(face_count) +
                                              " faces): is this the labels file of another mesh?");
            size_t i = size_t(f - 1);
            if (!labels[i].empty())
                throw geometry::MeshError(name, line,
                                          "face " + std::to_string(f) + " is labelled '" + labels[i] + "' on line " +
                                              std::to_string(labelled_at[i]) + " and '" + label + "' here");
            labels[i] = label;
            labelled_at[i] = line;
        }
    }
    size_t missing = size_t(std::count(labels.begin(), labels.end(), std::string()));
    if (missing) {
        size_t first = size_t(std::find(labels.begin(), labels.end(), std::string()) - labels.begin());
        throw geometry::MeshError(name, 0,
                                  std::to_string(missing) + " of " + std::to_string(face_count) +
                                      " faces have no label (the first is face " + std::to_string(first + 1) + ")");
    }
    return labels;
}

std::vector<std::string> read_coseg_labels(const std::filesystem::path& path, size_t face_count,
                                           const std::map<int, std::string>& names) {
    const std::string name = path.string();
    std::istringstream in(io::read_text_file(path));
    std::vector<std::string> labels;
    std::string token;
    size_t line = 0;
    std::string text;
    while (std::getline(in, text)) {
        ++line;
        std::istringstream ls(text);
        while (ls >> token) {
            int v = 0;
            auto [ptr, ec] = std::from_chars(token.data(), token.data() + token.size(), v);
            if (ec != std::errc() || ptr != token.data() + token.size())
                throw geometry::MeshError(name, line, "expected an integer label, found '" + token + "'");
            if (names.empty()) {
                labels.push_back(std::to_string(v));
                continue;
            }
            auto it = names.find(v);
            if (it == names.end())
                throw geometry::MeshError(name, line, "label " + std::to_string(v) + " has no name in the label map");
            labels.push_back(it->second);
        }
    }
    if (labels.size() != face_count)
        throw geometry::MeshError(name, 0,
                                  "has " + std::to_string(labels.size()) + " labels for a mesh of " +
                                      std::to_string(face_count) + " faces: is it the .seg file of another mesh?");
    return labels;
}

Model import_labeled_mesh(const std::filesystem::path& mesh_path, const std::vector<std::string>& source_labels,
                          ObjectClass c, const std::string& key, const ImportOptions& options, ImportReport* report) {
    geometry::MeshReadOptions read;
    read.allow_degenerate = false;
    return import_labeled_mesh(geometry::read_mesh(mesh_path, read), source_labels, c, key, mesh_path.string(), options,
                               report);
}

Model import_labeled_mesh(geometry::Mesh mesh, const std::vector<std::string>& source_labels, ObjectClass c,
                          const std::string& key, const std::string& source, const ImportOptions& options,
                          ImportReport* report) {
    if (source_labels.size() != mesh.faces.size())
        throw std::runtime_error(source + ": " + std::to_string(source_labels.size()) + " face labels for " +
                                 std::to_string(mesh.faces.size()) + " faces");
    std::vector<std::string> labels(source_labels.size());
    std::map<std::string, std::string> seen;
    for (size_t i = 0; i < labels.size(); ++i) {
        auto it = seen.find(source_labels[i]);
        if (it == seen.end()) {
            auto mapped = options.mapping.map(c, source_labels[i]);
            if (!mapped)
                throw std::runtime_error(source + ": label '" + source_labels[i] + "' has no mapping to a " +
                                         class_name(c) + " label; add it to the label mapping file");
            it = seen.emplace(source_labels[i], *mapped).first;
        }
        labels[i] = it->second;
    }
    AxisFrame frame;
    auto ov = options.overrides.find(key);
    if (ov != options.overrides.end())
        frame = ov->second;
    else
        frame = infer_frame(mesh, labels, c);
    glm::mat3 rotation = rotation_from_frame(frame);
    geometry::Mesh original = mesh;
    float scale = normalize_into_frame(mesh, rotation);
    if (ov == options.overrides.end()) {
        // Upright from the labels; the yaw from the model's own mirror plane, when it stands
        // upright but is turned about the vertical (some collection models are): turn it so
        // the plane is x = const and the front stays the nearer of +-z.
        std::vector<glm::vec3> pts =
            geometry::sample_surface(mesh, options.analysis.model_samples, options.analysis.seed);
        geometry::SymmetryResult sym = geometry::detect_global_symmetry(pts, options.analysis.symmetry_threshold);
        glm::vec3 n = sym.plane.normal;
        if (sym.found && std::abs(n.y) < 0.2f && std::abs(n.x) < std::cos(glm::radians(3.0f))) {
            float angle = std::atan2(n.z, n.x);  // turning by +angle about y takes n to +x
            if (std::abs(angle) > glm::half_pi<float>()) angle -= angle > 0.0f ? glm::pi<float>() : -glm::pi<float>();
            float ca = std::cos(angle), sa = std::sin(angle);
            // Rotation about +y taking (cos a, 0, sin a) to (1, 0, 0); glm takes columns.
            glm::mat3 yaw(glm::vec3(ca, 0.0f, -sa), glm::vec3(0.0f, 1.0f, 0.0f), glm::vec3(sa, 0.0f, ca));
            rotation = yaw * rotation;
            mesh = original;
            scale = normalize_into_frame(mesh, rotation);
        }
    }
    Model model = cut_into_parts(mesh, labels, c, key, source, options.analysis);
    model.orientation = rotation;
    model.scale = scale;
    if (report && !model.symmetry.found)
        report->warnings.push_back(source + ": no global reflection plane found (best error " +
                                   std::to_string(model.symmetry.error) + " of the diagonal)");
    return model;
}

}  // namespace s2d::database
