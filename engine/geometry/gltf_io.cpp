#include "engine/geometry/gltf_io.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <type_traits>

#include <glm/gtc/quaternion.hpp>
#include <glm/gtc/type_ptr.hpp>
#include <tiny_gltf.h>

#include "engine/geometry/curvature.h"

namespace s2d::geometry {
namespace {

tinygltf::Value to_value(const nlohmann::json& j) {
    if (j.is_object()) {
        tinygltf::Value::Object o;
        for (auto& [k, v] : j.items()) o[k] = to_value(v);
        return tinygltf::Value(o);
    }
    if (j.is_array()) {
        tinygltf::Value::Array a;
        for (const auto& v : j) a.push_back(to_value(v));
        return tinygltf::Value(a);
    }
    if (j.is_string()) return tinygltf::Value(j.get<std::string>());
    if (j.is_boolean()) return tinygltf::Value(j.get<bool>());
    if (j.is_number_integer()) return tinygltf::Value(j.get<int>());
    if (j.is_number()) return tinygltf::Value(j.get<double>());
    return tinygltf::Value();
}

nlohmann::json from_value(const tinygltf::Value& v) {
    if (v.IsObject()) {
        nlohmann::json o = nlohmann::json::object();
        for (const auto& k : v.Keys()) o[k] = from_value(v.Get(k));
        return o;
    }
    if (v.IsArray()) {
        nlohmann::json a = nlohmann::json::array();
        for (size_t i = 0; i < v.ArrayLen(); ++i) a.push_back(from_value(v.Get(int(i))));
        return a;
    }
    if (v.IsString()) return v.Get<std::string>();
    if (v.IsBool()) return v.Get<bool>();
    if (v.IsInt()) return v.Get<int>();
    if (v.IsNumber()) return v.GetNumberAsDouble();
    return nullptr;
}

int add_view(tinygltf::Model& model, const void* data, size_t bytes, int target) {
    tinygltf::Buffer& buffer = model.buffers[0];
    while (buffer.data.size() % 4) buffer.data.push_back(0);
    tinygltf::BufferView view;
    view.buffer = 0;
    view.byteOffset = buffer.data.size();
    view.byteLength = bytes;
    view.target = target;
    const auto* p = static_cast<const unsigned char*>(data);
    buffer.data.insert(buffer.data.end(), p, p + bytes);
    model.bufferViews.push_back(view);
    return int(model.bufferViews.size() - 1);
}

glm::mat4 node_matrix(const tinygltf::Node& n) {
    if (n.matrix.size() == 16) {
        glm::dmat4 m;
        std::memcpy(glm::value_ptr(m), n.matrix.data(), 16 * sizeof(double));
        return glm::mat4(m);
    }
    glm::mat4 t(1.0f), r(1.0f), s(1.0f);
    if (n.translation.size() == 3)
        t = glm::translate(glm::mat4(1.0f), glm::vec3(n.translation[0], n.translation[1], n.translation[2]));
    if (n.rotation.size() == 4)
        r = glm::mat4_cast(
            glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
    if (n.scale.size() == 3) s = glm::scale(glm::mat4(1.0f), glm::vec3(n.scale[0], n.scale[1], n.scale[2]));
    return t * r * s;
}

// Entry `index` of one of the file's arrays (accessors, buffer views, nodes, ...); an index
// the file does not have is refused naming the file and the array.
template <typename T>
const T& entry(const std::vector<T>& items, int index, const char* what, const std::string& file) {
    if (index < 0 || size_t(index) >= items.size())
        throw std::runtime_error(file + ": " + what + " " + std::to_string(index) + " does not exist (the file has " +
                                 std::to_string(items.size()) + ")");
    return items[size_t(index)];
}

// Reads accessor `index` as floats or integers into `out` (components per element `width`).
template <typename T>
std::vector<T> read_accessor(const tinygltf::Model& model, int index, int width, const std::string& file) {
    const tinygltf::Accessor& a = entry(model.accessors, index, "accessor", file);
    const tinygltf::BufferView& v = entry(model.bufferViews, a.bufferView, "buffer view", file);
    const tinygltf::Buffer& b = entry(model.buffers, v.buffer, "buffer", file);
    size_t component = size_t(tinygltf::GetComponentSizeInBytes(uint32_t(a.componentType)));
    if (component == 0 || component > 8)
        throw std::runtime_error(file + ": accessor " + std::to_string(index) + " has an unknown component type");
    size_t stride = v.byteStride ? v.byteStride : component * size_t(width);
    // The last element must lie inside the buffer before anything is allocated for a count the
    // file claims (a hostile one claims billions).
    const size_t element = component * size_t(width);
    const size_t start = v.byteOffset + a.byteOffset;
    if (a.count > 0 &&
        (start > b.data.size() || (a.count - 1) > (b.data.size() - start) / std::max<size_t>(stride, 1) ||
         start + (a.count - 1) * stride + element > b.data.size()))
        throw std::runtime_error(file + ": accessor " + std::to_string(index) + " claims " + std::to_string(a.count) +
                                 " elements, more than its buffer holds");
    // Indices are unsigned integers in glTF; floats read as indices could be anything (-1,
    // 1e30, NaN), and converting them is undefined (UBSan, found by fuzzing).
    if (std::is_integral_v<T> && a.componentType == TINYGLTF_COMPONENT_TYPE_FLOAT)
        throw std::runtime_error(file + ": accessor " + std::to_string(index) + " holds floats where indices belong");
    std::vector<T> out(a.count * size_t(width));
    for (size_t i = 0; i < a.count; ++i)
        for (int c = 0; c < width; ++c) {
            size_t at = v.byteOffset + a.byteOffset + i * stride + size_t(c) * component;
            if (at + component > b.data.size())
                throw std::runtime_error(file + ": accessor " + std::to_string(index) + " runs past its buffer");
            const unsigned char* p = b.data.data() + at;
            double value = 0.0;
            switch (a.componentType) {
                case TINYGLTF_COMPONENT_TYPE_FLOAT: {
                    float f;
                    std::memcpy(&f, p, 4);
                    value = f;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT: {
                    uint32_t u;
                    std::memcpy(&u, p, 4);
                    value = u;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_SHORT: {
                    uint16_t u;
                    std::memcpy(&u, p, 2);
                    value = u;
                    break;
                }
                case TINYGLTF_COMPONENT_TYPE_UNSIGNED_BYTE: value = *p; break;
                default:
                    throw std::runtime_error(file + ": unsupported accessor component type " +
                                             std::to_string(a.componentType));
            }
            out[i * size_t(width) + size_t(c)] = T(value);
        }
    return out;
}

}  // namespace

void write_gltf(const std::filesystem::path& path, const std::vector<NamedMesh>& nodes,
                const nlohmann::json& scene_extras) {
    tinygltf::Model model;
    model.asset.version = "2.0";
    model.asset.generator = "s2d";
    model.buffers.emplace_back();
    tinygltf::Scene scene;
    scene.extras = to_value(scene_extras);
    tinygltf::Material material;
    material.name = "s2d part";
    material.pbrMetallicRoughness.baseColorFactor = {0.8, 0.8, 0.8, 1.0};
    model.materials.push_back(material);
    for (const NamedMesh& n : nodes) {
        if (n.mesh.positions.empty() || n.mesh.faces.empty())
            throw std::runtime_error(path.string() + ": node '" + n.name + "' is empty");
        std::vector<glm::vec3> normals = vertex_normals(n.mesh);
        Bounds b = bounds(n.mesh);
        tinygltf::Accessor pos;
        pos.bufferView =
            add_view(model, n.mesh.positions.data(), n.mesh.positions.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER);
        pos.componentType = TINYGLTF_COMPONENT_TYPE_FLOAT;
        pos.count = n.mesh.positions.size();
        pos.type = TINYGLTF_TYPE_VEC3;
        pos.minValues = {b.min.x, b.min.y, b.min.z};
        pos.maxValues = {b.max.x, b.max.y, b.max.z};
        model.accessors.push_back(pos);
        tinygltf::Accessor nrm = pos;
        nrm.bufferView = add_view(model, normals.data(), normals.size() * 12, TINYGLTF_TARGET_ARRAY_BUFFER);
        nrm.minValues.clear();
        nrm.maxValues.clear();
        model.accessors.push_back(nrm);
        tinygltf::Accessor idx;
        idx.bufferView =
            add_view(model, n.mesh.faces.data(), n.mesh.faces.size() * 12, TINYGLTF_TARGET_ELEMENT_ARRAY_BUFFER);
        idx.componentType = TINYGLTF_COMPONENT_TYPE_UNSIGNED_INT;
        idx.count = n.mesh.faces.size() * 3;
        idx.type = TINYGLTF_TYPE_SCALAR;
        model.accessors.push_back(idx);
        tinygltf::Primitive prim;
        prim.attributes["POSITION"] = int(model.accessors.size() - 3);
        prim.attributes["NORMAL"] = int(model.accessors.size() - 2);
        prim.indices = int(model.accessors.size() - 1);
        prim.mode = TINYGLTF_MODE_TRIANGLES;
        prim.material = 0;
        tinygltf::Mesh mesh;
        mesh.name = n.name;
        mesh.primitives.push_back(prim);
        model.meshes.push_back(mesh);
        tinygltf::Node node;
        node.name = n.name;
        node.mesh = int(model.meshes.size() - 1);
        node.extras = to_value(n.extras);
        model.nodes.push_back(node);
        scene.nodes.push_back(int(model.nodes.size() - 1));
    }
    model.scenes.push_back(scene);
    model.defaultScene = 0;
    bool binary = path.extension() == ".glb";
    // tinygltf writes straight to the path; write beside it and rename, so no reader ever sees
    // half a file.
    std::filesystem::path tmp = path;
    tmp += ".tmp";
    tinygltf::TinyGLTF writer;
    if (!writer.WriteGltfSceneToFile(&model, tmp.string(), true, true, !binary, binary))
        throw std::runtime_error(path.string() + ": cannot write glTF");
    std::error_code ec;
    std::filesystem::rename(tmp, path, ec);
    if (ec) throw std::runtime_error(path.string() + ": cannot replace the file (" + ec.message() + ")");
}

GltfScene read_gltf(const std::filesystem::path& path) {
    const std::string file = path.string();
    tinygltf::TinyGLTF loader;
    tinygltf::Model model;
    std::string err, warn;
    bool ok = path.extension() == ".glb" ? loader.LoadBinaryFromFile(&model, &err, &warn, file)
                                         : loader.LoadASCIIFromFile(&model, &err, &warn, file);
    if (!ok) throw std::runtime_error(file + ": cannot load glTF (" + (err.empty() ? warn : err) + ")");
    GltfScene scene;
    int scene_index = model.defaultScene >= 0 ? model.defaultScene : 0;
    if (model.scenes.empty()) throw std::runtime_error(file + ": glTF has no scene");
    const tinygltf::Scene& s = entry(model.scenes, scene_index, "scene", file);
    // Extras may be any JSON value, or absent; GltfScene promises an object.
    scene.extras = from_value(s.extras);
    if (!scene.extras.is_object()) scene.extras = nlohmann::json::object();
    // Walk the node tree, applying transforms.
    std::vector<std::pair<int, glm::mat4>> stack;
    // Depth first, in file order: push in reverse so the first node comes off first.
    for (auto it = s.nodes.rbegin(); it != s.nodes.rend(); ++it) stack.push_back({*it, glm::mat4(1.0f)});
    // glTF's nodes form trees: a node met twice is a cycle (which would never end) or a shared child.
    std::vector<bool> seen(model.nodes.size(), false);
    while (!stack.empty()) {
        auto [index, parent] = stack.back();
        stack.pop_back();
        const tinygltf::Node& node = entry(model.nodes, index, "node", file);
        if (seen[size_t(index)])
            throw std::runtime_error(file + ": node " + std::to_string(index) +
                                     " is reached twice (a cycle in the node tree, or a node with two parents)");
        seen[size_t(index)] = true;
        glm::mat4 world = parent * node_matrix(node);
        for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back({*it, world});
        if (node.mesh < 0) continue;
        const tinygltf::Mesh& mesh = entry(model.meshes, node.mesh, "mesh", file);
        NamedMesh out;
        out.name = !node.name.empty() ? node.name : mesh.name;
        out.extras = from_value(node.extras);
        if (!out.extras.is_object()) out.extras = nlohmann::json::object();
        for (const tinygltf::Primitive& prim : mesh.primitives) {
            if (prim.mode != TINYGLTF_MODE_TRIANGLES && prim.mode != -1)
                throw std::runtime_error(file + ": node '" + out.name + "' has a primitive that is not triangles");
            auto it = prim.attributes.find("POSITION");
            if (it == prim.attributes.end())
                throw std::runtime_error(file + ": node '" + out.name + "' has no POSITION");
            std::vector<float> p = read_accessor<float>(model, it->second, 3, file);
            uint32_t base = uint32_t(out.mesh.positions.size());
            for (size_t i = 0; i + 2 < p.size(); i += 3) {
                // A NaN or infinite coordinate (in the buffer, or made by the node's transform)
                // would reach the analysis as distances that are not numbers.
                const glm::vec3 v = glm::vec3(world * glm::vec4(p[i], p[i + 1], p[i + 2], 1.0f));
                if (!std::isfinite(v.x) || !std::isfinite(v.y) || !std::isfinite(v.z))
                    throw std::runtime_error(
                        file + ": node '" + out.name + "' has vertex " + std::to_string(i / 3) +
                        " at a position that is not finite (in its buffer or after its transform)");
                out.mesh.positions.push_back(v);
            }
            size_t count = p.size() / 3;
            std::vector<uint32_t> idx;
            if (prim.indices >= 0)
                idx = read_accessor<uint32_t>(model, prim.indices, 1, file);
            else
                for (uint32_t i = 0; i < count; ++i) idx.push_back(i);
            for (size_t i = 0; i + 2 < idx.size(); i += 3) {
                if (idx[i] >= count || idx[i + 1] >= count || idx[i + 2] >= count)
                    throw std::runtime_error(file + ": node '" + out.name + "' has an index out of range");
                out.mesh.faces.push_back(glm::uvec3(idx[i], idx[i + 1], idx[i + 2]) + glm::uvec3(base));
            }
        }
        scene.nodes.push_back(std::move(out));
    }
    return scene;
}

}  // namespace s2d::geometry
