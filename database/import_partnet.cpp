#include "database/import_partnet.h"

#include <algorithm>
#include <cctype>
#include <set>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/geometry/mesh_io.h"
#include "engine/geometry/one_sided.h"
#include "engine/io/json_file.h"

namespace s2d::database {
namespace fs = std::filesystem;
namespace {

using Node = PartNetShape::Node;

// An obj name must stay inside objs/: PartNet's are "original-12" and "new-3".
bool safe_obj_name(const std::string& name) {
    if (name.empty() || name.size() > 128 || name == "." || name == "..") return false;
    return std::all_of(name.begin(), name.end(),
                       [](unsigned char ch) { return std::isalnum(ch) || ch == '-' || ch == '_' || ch == '.'; });
}

Node read_node(const nlohmann::json& j, const std::string& file, const std::string& parent_path) {
    const std::string where = parent_path.empty() ? "the root node" : "a node under " + parent_path;
    if (!j.is_object()) throw std::runtime_error(file + ": " + where + " is not an object");
    auto name = j.find("name");
    if (name == j.end() || !name->is_string() || name->get<std::string>().empty())
        throw std::runtime_error(file + ": " + where + " has no \"name\" string");
    Node node;
    node.name = name->get<std::string>();
    if (node.name.find('/') != std::string::npos)
        throw std::runtime_error(file + ": node name '" + node.name + "' holds a '/'");
    const std::string path = parent_path.empty() ? node.name : parent_path + "/" + node.name;
    if (auto objs = j.find("objs"); objs != j.end()) {
        if (!objs->is_array()) throw std::runtime_error(file + ": " + path + ": \"objs\" is not an array");
        for (const auto& o : *objs) {
            if (!o.is_string() || !safe_obj_name(o.get<std::string>()))
                throw std::runtime_error(file + ": " + path + ": " + o.dump() +
                                         " is no obj name (letters, digits, '-', '_', '.')");
            node.objs.push_back(o.get<std::string>());
        }
    }
    if (auto children = j.find("children"); children != j.end()) {
        if (!children->is_array()) throw std::runtime_error(file + ": " + path + ": \"children\" is not an array");
        for (const auto& c : *children) node.children.push_back(read_node(c, file, path));
    }
    return node;
}

std::string meta_string(const nlohmann::json& meta, const char* key, const std::string& file) {
    auto it = meta.find(key);
    if (it == meta.end()) return "";
    if (!it->is_string()) throw std::runtime_error(file + ": \"" + key + "\" is not a string");
    return it->get<std::string>();
}

// The mapping entry that reaches the node at `path`: a key with a '/' matches the end of the
// path at a name boundary ("chair/chair_seat" is the seat, not the footrest's
// "chair/footrest/chair_seat"); a key without one matches the node's name at any depth. The
// longest key that matches wins, so a precise entry beats a general one.
std::optional<std::string> entry_for(const std::map<std::string, std::string>& entries, const std::string& path,
                                     const std::string& name) {
    const std::string* best = nullptr;
    size_t best_length = 0;
    for (const auto& [key, label] : entries) {
        bool matches = key.find('/') == std::string::npos
                           ? key == name
                           : path == key || (path.size() > key.size() &&
                                             path.compare(path.size() - key.size(), key.size(), key) == 0 &&
                                             path[path.size() - key.size() - 1] == '/');
        if (matches && key.size() > best_length) {
            best = &label;
            best_length = key.size();
        }
    }
    if (!best) return std::nullopt;
    return *best;
}

void collect_objs(const Node& node, std::vector<std::string>& out) {
    out.insert(out.end(), node.objs.begin(), node.objs.end());
    for (const Node& c : node.children) collect_objs(c, out);
}

struct Labeller {
    const std::map<std::string, std::string>& entries;
    const Node* root = nullptr;
    PartNetLabelling out;

    bool reaches(const Node& node, const std::string& path) const {
        if (entry_for(entries, path, node.name)) return true;
        return std::any_of(node.children.begin(), node.children.end(),
                           [&](const Node& c) { return reaches(c, path + "/" + c.name); });
    }
    void walk(const Node& node, const std::string& path) {
        if (auto label = entry_for(entries, path, node.name)) {
            std::vector<std::string> objs;
            collect_objs(node, objs);
            for (const std::string& o : objs) out.objs.emplace_back(o, *label);
            return;
        }
        // Nothing below maps: the subtree is reported whole, by its own path (below the root,
        // which is the whole shape: its children say more).
        if (!reaches(node, path) && (&node != root || node.children.empty())) {
            std::vector<std::string> objs;
            collect_objs(node, objs);
            if (!objs.empty()) out.unmapped.push_back(path);
            return;
        }
        // Objs on a node that has children (result_after_merging.json lists them on every node;
        // result.json only on leaves) belong to the children, which are walked.
        for (const Node& c : node.children) walk(c, path + "/" + c.name);
    }
};

}  // namespace

bool is_partnet_shape(const fs::path& dir) {
    std::error_code ec;
    return fs::is_regular_file(dir / "result.json", ec) && fs::is_regular_file(dir / "meta.json", ec);
}

std::optional<ObjectClass> partnet_class(const std::string& model_cat) {
    if (model_cat == "Chair") return ObjectClass::Chair;
    if (model_cat == "Table") return ObjectClass::Table;
    if (model_cat == "Lamp") return ObjectClass::Lamp;
    if (model_cat == "Vase") return ObjectClass::Vase;
    return std::nullopt;
}

LabelMapping partnet_mapping() {
    LabelMapping m;
    // The chair's parts are children of the root; "chair/..." keeps the footrest's own seat and
    // base (chair/footrest/chair_seat) from being taken for the chair's.
    m.by_class[ObjectClass::Chair] = {{"chair/chair_back", "back"},
                                      {"chair/chair_head", "back"},  // a headrest sits on the back
                                      {"chair/chair_seat", "seat"},
                                      {"chair/chair_base", "legs"},
                                      {"chair/chair_arm", "armrest"}};
    // Tables come in is-a kinds (regular_table, desk, picnic_table/regular_table, ...): by name.
    m.by_class[ObjectClass::Table] = {{"tabletop", "top"}, {"table_base", "legs"}, {"drawer_base", "legs"}};
    m.by_class[ObjectClass::Lamp] = {{"lamp_base", "base"},  {"street_lamp_base", "base"}, {"lava_lamp_bottom", "base"},
                                     {"lamp_body", "pole"},  {"lamp_post", "pole"},        {"lamp_arm", "pole"},
                                     {"lamp_head", "shade"}, {"lava_lamp_glass", "shade"}};
    // PartNet's vases ("pot") have a body and a base; a mug imported as a vase, its handle.
    m.by_class[ObjectClass::Vase] = {{"body", "body"}, {"base", "base"}, {"neck", "neck"}, {"handle", "handle"}};
    return m;
}

LabelMapping partnet_mapping_with(const LabelMapping& user) {
    LabelMapping m = partnet_mapping();
    for (const auto& [c, entries] : user.by_class)
        for (const auto& [key, label] : entries) m.by_class[c][key] = label;
    return m;
}

PartNetMeta read_partnet_meta(const fs::path& dir) {
    const fs::path meta_path = dir / "meta.json";
    const nlohmann::json meta = io::read_json_file(meta_path);
    if (!meta.is_object())
        throw std::runtime_error(meta_path.string() + ": expected an object (model_cat, anno_id, ...)");
    PartNetMeta m;
    m.category = meta_string(meta, "model_cat", meta_path.string());
    if (m.category.empty()) throw std::runtime_error(meta_path.string() + ": no \"model_cat\" (the shape's category)");
    m.anno_id = meta_string(meta, "anno_id", meta_path.string());
    if (m.anno_id.empty()) m.anno_id = dir.filename().string();
    if (!safe_obj_name(m.anno_id))
        throw std::runtime_error(meta_path.string() + ": anno_id '" + m.anno_id + "' is no folder name");
    return m;
}

PartNetShape read_partnet_shape(const fs::path& dir) {
    PartNetShape shape;
    shape.dir = dir;
    shape.meta = read_partnet_meta(dir);
    const fs::path result_path = dir / "result.json";
    const std::string file = result_path.string();
    const nlohmann::json result = io::read_json_file(result_path);
    if (!result.is_array() || result.size() != 1)
        throw std::runtime_error(file + ": expected an array holding the one root node");
    shape.root = read_node(result[0], file, "");
    return shape;
}

PartNetLabelling label_partnet_parts(const PartNetShape& shape, ObjectClass c, const LabelMapping& mapping) {
    static const std::map<std::string, std::string> none;
    auto it = mapping.by_class.find(c);
    Labeller labeller{it != mapping.by_class.end() ? it->second : none, &shape.root, {}};
    labeller.walk(shape.root, shape.root.name);
    std::map<std::string, std::string> label_of;
    for (const auto& [obj, label] : labeller.out.objs) {
        auto [at, fresh] = label_of.emplace(obj, label);
        if (!fresh)
            throw std::runtime_error((shape.dir / "result.json").string() + ": obj '" + obj + "' is listed twice");
    }
    return labeller.out;
}

Model import_partnet_shape(const PartNetShape& shape, ObjectClass c, const ImportOptions& options,
                           ImportReport* report) {
    const std::string source = shape.dir.string();
    PartNetLabelling labelling = label_partnet_parts(shape, c, options.mapping);
    if (report)
        for (const std::string& path : labelling.unmapped) report->left_out[path] += 1;
    if (labelling.objs.empty()) {
        std::string unmapped;
        for (const std::string& p : labelling.unmapped) unmapped += (unmapped.empty() ? "" : ", ") + p;
        throw std::runtime_error(source + ": no part maps to a " + std::string(class_name(c)) +
                                 " label (parts: " + (unmapped.empty() ? std::string("none with meshes") : unmapped) +
                                 "); add them to the label mapping file");
    }
    geometry::Mesh mesh;
    std::vector<std::string> labels;
    geometry::MeshReadOptions read;
    read.allow_degenerate = true;  // real annotations carry a few slivers; they are dropped
    for (const auto& [obj, label] : labelling.objs) {
        const fs::path path = shape.dir / "objs" / (obj + ".obj");
        geometry::MeshReadReport read_report;
        geometry::Mesh part = geometry::read_obj(path, read, &read_report);
        if (report && !read_report.warnings.empty())
            report->warnings.push_back(path.string() + ": " + std::to_string(read_report.warnings.size()) +
                                       " degenerate faces dropped");
        part.face_groups.clear();
        part.group_names.clear();
        geometry::append(mesh, part);
        labels.resize(mesh.faces.size(), label);
    }
    // Labels ride through as face groups, so the faces make_one_sided keeps keep theirs.
    std::vector<std::string> names;
    std::map<std::string, uint32_t> group;
    mesh.face_groups.resize(labels.size());
    for (size_t f = 0; f < labels.size(); ++f) {
        auto [it, fresh] = group.emplace(labels[f], uint32_t(names.size()));
        if (fresh) names.push_back(labels[f]);
        mesh.face_groups[f] = it->second;
    }
    mesh.group_names = names;
    geometry::Mesh one_sided = geometry::make_one_sided(mesh);
    std::vector<std::string> face_labels(one_sided.faces.size());
    for (size_t f = 0; f < face_labels.size(); ++f) face_labels[f] = names[one_sided.face_groups[f]];
    one_sided.face_groups.clear();
    one_sided.group_names.clear();
    // The labels are s2d's already: each maps to itself.
    ImportOptions own = options;
    own.mapping.by_class[c].clear();
    for (const std::string& l : class_labels(c)) own.mapping.by_class[c][l] = l;
    return import_labeled_mesh(std::move(one_sided), face_labels, c, "partnet/" + shape.meta.anno_id, source, own,
                               report);
}

}  // namespace s2d::database
