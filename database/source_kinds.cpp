#include "database/source_kinds.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <set>
#include <stdexcept>

#include "database/import_gltf.h"
#include "database/import_partnet.h"
#include "database/source_folders.h"
#include "engine/geometry/mesh_io.h"

namespace s2d::database {
namespace {

namespace fs = std::filesystem;

void require_classes(const DetectedSource& d, const fs::path& root) {
    for (const SourceUnit& u : d.units)
        if (!u.object_class)
            throw std::runtime_error(u.dir.string() + ": " + source_kind_name(d.kind) +
                                     " models, but no class in the folder's name; "
                                     "name it with --class (chair, table, airplane, bird, vase, lamp)" +
                                     (u.dir == root ? "" : " or rename the folder"));
}

// Units of one class each, named by their folders (or --class).
DetectedSource units_by_folder(SourceKind kind, const SourceRequest& request, const std::vector<fs::path>& dirs) {
    DetectedSource d;
    d.kind = kind;
    for (const fs::path& dir : dirs) d.units.push_back({dir, class_of(dir, request.path, request.object_class), ""});
    require_classes(d, request.path);
    return d;
}

LabelMapping mapping_or(const SourceRequest& request, LabelMapping own) {
    return request.mapping.empty() ? own : read_label_mapping(request.mapping);
}

// ---- Labeled PSB: category folders holding <id>.off with <id>_labels.txt ---------------------

bool is_psb_category(const fs::path& dir) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(dir, ec))
        if (f.path().filename().string().ends_with("_labels.txt")) return true;
    return false;
}

std::optional<DetectedSource> detect_psb(const SourceRequest& request) {
    const fs::path& root = request.path;
    std::set<std::string> present;
    for (const fs::path& c : subfolders(root))
        if (is_psb_category(c)) present.insert(c.filename().string());
    if (present.empty()) return std::nullopt;
    DetectedSource d;
    d.kind = SourceKind::LabeledPsb;
    std::string list;
    for (const std::string& p : present) list += (list.empty() ? "" : ", ") + p;
    if (!request.categories.empty()) {
        for (const std::string& want : request.categories) {
            if (!present.count(want))
                throw std::runtime_error((root / want).string() + ": no such category folder (present: " + list + ")");
            if (!parse_class(want))
                throw std::runtime_error(root.string() + ": category '" + want + "' is no s2d class");
            d.units.push_back({root / want, parse_class(want), want});
        }
        return d;
    }
    for (const std::string& name : present) {
        if (auto c = parse_class(name))
            d.units.push_back({root / name, c, name});
        else
            d.notes.push_back((root / name).string() + ": category '" + name + "' is no s2d class; skipped");
    }
    if (d.units.empty())
        throw std::runtime_error(root.string() + ": a Labeled PSB folder, but none of its categories (" + list +
                                 ") is an s2d class");
    return d;
}

std::vector<ModelJob> list_psb(const SourceRequest& request, const DetectedSource& d, ImportReport* report) {
    std::vector<ModelJob> jobs;
    for (const SourceUnit& u : d.units) {
        size_t taken = 0;
        for (const fs::path& off : files_with(u.dir, {".off"})) {
            if (request.limit && taken >= request.limit) break;
            const fs::path labels = off.parent_path() / (off.stem().string() + "_labels.txt");
            if (!fs::exists(labels)) {
                if (report)
                    report->warnings.push_back(off.string() + ": no " + labels.filename().string() + "; skipped");
                continue;
            }
            jobs.push_back({off, labels, u.object_class, u.category + "/" + off.stem().string()});
            ++taken;
        }
    }
    return jobs;
}

Model import_psb(const ModelJob& j, const SourceRequest&, const DetectedSource&, const ImportOptions& options,
                 ImportReport* report) {
    const geometry::Mesh probe = geometry::read_off(j.file);
    return import_labeled_mesh(j.file, read_psb_labels(j.labels, probe.faces.size()), *j.object_class, j.key, options,
                               report);
}

LabelMapping psb_mapping(const SourceRequest& request) { return mapping_or(request, labeled_psb_mapping()); }

// ---- PartNet: shape folders (meta.json, result.json, objs/) -----------------------------------

std::optional<DetectedSource> detect_partnet(const SourceRequest& request) {
    const std::vector<fs::path> shapes = find_units(request.path, is_partnet_shape);
    if (shapes.empty()) return std::nullopt;
    // The class of each shape is in its meta.json, read when the source is listed.
    DetectedSource d;
    d.kind = SourceKind::PartNet;
    for (const fs::path& dir : shapes) d.units.push_back({dir, request.object_class, ""});
    return d;
}

// Each shape's category from its meta.json, so that --categories, --limit and the shapes of
// categories s2d has no labels for are settled before any is imported.
std::vector<ModelJob> list_partnet(const SourceRequest& request, const DetectedSource& d, ImportReport* report) {
    std::map<ObjectClass, size_t> taken;
    std::map<std::string, size_t> skipped;
    auto lower = [](std::string t) {
        std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
        return t;
    };
    std::set<std::string> wanted;
    for (const std::string& c : request.categories) wanted.insert(lower(c));
    std::vector<ModelJob> jobs;
    for (const SourceUnit& u : d.units) {
        const PartNetMeta meta = read_partnet_meta(u.dir);
        if (!wanted.empty() && !wanted.count(lower(meta.category))) continue;
        const std::optional<ObjectClass> c = u.object_class ? u.object_class : partnet_class(meta.category);
        if (!c) {
            ++skipped[meta.category];
            continue;
        }
        if (request.limit && taken[*c] >= request.limit) continue;
        ++taken[*c];
        jobs.push_back({u.dir, {}, *c, "partnet/" + meta.anno_id});
    }
    for (const auto& [category, n] : skipped)
        if (report)
            report->warnings.push_back(
                request.path.string() + ": " + std::to_string(n) + " PartNet shape" + (n == 1 ? "" : "s") +
                " of category '" + category +
                "' skipped: s2d has no labels for it (import them as a class with --categories " + category +
                " --class CLASS and a --mapping file)");
    if (jobs.empty()) {
        std::string found;
        for (const auto& [category, n] : skipped)
            found += (found.empty() ? "" : ", ") + std::to_string(n) + " " + category;
        throw std::runtime_error(
            request.path.string() + ": PartNet shapes, but none of a category s2d can import" +
            (wanted.empty() ? std::string(" (Chair, Table, Lamp, Vase)") : std::string(" among --categories")) +
            (found.empty() ? std::string()
                           : "; found " + found + " (import one as a class with --categories NAME --class CLASS)"));
    }
    return jobs;
}

Model import_partnet(const ModelJob& j, const SourceRequest&, const DetectedSource&, const ImportOptions& options,
                     ImportReport* report) {
    return import_partnet_shape(read_partnet_shape(j.file), *j.object_class, options, report);
}

// PartNet's default mapping, a mapping file's entries on top.
LabelMapping partnet_source_mapping(const SourceRequest& request) {
    return request.mapping.empty() ? partnet_mapping() : partnet_mapping_with(read_label_mapping(request.mapping));
}

// ---- COSEG: .off shapes and their .seg files, as shapes/ + gt/ or side by side ----------------

struct CosegPair {
    fs::path shapes, segs;
};

std::optional<CosegPair> coseg_pair(const fs::path& dir) {
    if (fs::is_directory(dir / "shapes") && fs::is_directory(dir / "gt") &&
        !files_with(dir / "shapes", {".off"}).empty() && !files_with(dir / "gt", {".seg"}).empty())
        return CosegPair{dir / "shapes", dir / "gt"};
    if (!files_with(dir, {".off"}).empty() && !files_with(dir, {".seg"}).empty()) return CosegPair{dir, dir};
    return std::nullopt;
}

std::optional<DetectedSource> detect_coseg(const SourceRequest& request) {
    const std::vector<fs::path> units =
        find_units(request.path, [](const fs::path& p) { return coseg_pair(p).has_value(); });
    if (units.empty()) return std::nullopt;
    return units_by_folder(SourceKind::Coseg, request, units);
}

std::vector<ModelJob> list_coseg(const SourceRequest& request, const DetectedSource& d, ImportReport* report) {
    std::vector<ModelJob> jobs;
    for (const SourceUnit& u : d.units) {
        const CosegPair pair = *coseg_pair(u.dir);
        size_t taken = 0;
        for (const fs::path& off : files_with(pair.shapes, {".off"})) {
            if (request.limit && taken >= request.limit) break;
            const fs::path seg = pair.segs / (off.stem().string() + ".seg");
            if (!fs::exists(seg)) {
                if (report) report->warnings.push_back(off.string() + ": no " + seg.string() + "; skipped");
                continue;
            }
            jobs.push_back({off, seg, u.object_class, model_key(request.path, off)});
            ++taken;
        }
    }
    return jobs;
}

Model import_coseg(const ModelJob& j, const SourceRequest&, const DetectedSource&, const ImportOptions& options,
                   ImportReport* report) {
    const geometry::Mesh probe = geometry::read_off(j.file);
    // COSEG labels are numbers; the mapping names them.
    return import_labeled_mesh(j.file, read_coseg_labels(j.labels, probe.faces.size(), {}), *j.object_class, j.key,
                               options, report);
}

LabelMapping coseg_source_mapping(const SourceRequest& request) { return mapping_or(request, coseg_mapping()); }

// ---- glTF folders: files whose nodes name the parts -------------------------------------------

std::optional<DetectedSource> detect_gltf(const SourceRequest& request) {
    if (files_with(request.path, {".glb", ".gltf"}).empty()) return std::nullopt;
    DetectedSource d;
    d.kind = SourceKind::GltfFolder;
    // Each file's scene extras may name its class; the folder's name is only the fallback.
    d.units.push_back({request.path, class_of(request.path, request.path, std::nullopt), ""});
    return d;
}

std::vector<ModelJob> list_gltf(const SourceRequest& request, const DetectedSource& d, ImportReport*) {
    std::vector<ModelJob> jobs;
    for (const SourceUnit& u : d.units) {
        size_t taken = 0;
        for (const fs::path& f : files_with(u.dir, {".glb", ".gltf"})) {
            if (request.limit && taken >= request.limit) break;
            jobs.push_back({f, {}, request.object_class, fs::relative(f, request.path).generic_string()});
            ++taken;
        }
    }
    return jobs;
}

Model import_gltf(const ModelJob& j, const SourceRequest& request, const DetectedSource& d,
                  const ImportOptions& options, ImportReport* report) {
    return import_gltf_model(j.file, request.object_class, options, report, d.units.front().object_class);
}

LabelMapping default_source_mapping(const SourceRequest& request) { return mapping_or(request, labeled_psb_mapping()); }

// ---- OBJ folders: files whose groups or objects name the parts --------------------------------

std::optional<DetectedSource> detect_obj(const SourceRequest& request) {
    const std::vector<fs::path> units =
        find_units(request.path, [](const fs::path& p) { return !files_with(p, {".obj"}).empty(); });
    if (units.empty()) return std::nullopt;
    return units_by_folder(SourceKind::ObjFolder, request, units);
}

std::vector<ModelJob> list_obj(const SourceRequest& request, const DetectedSource& d, ImportReport*) {
    std::vector<ModelJob> jobs;
    for (const SourceUnit& u : d.units) {
        size_t taken = 0;
        for (const fs::path& obj : files_with(u.dir, {".obj"})) {
            if (request.limit && taken >= request.limit) break;
            jobs.push_back({obj, {}, u.object_class, model_key(request.path, obj)});
            ++taken;
        }
    }
    return jobs;
}

Model import_obj(const ModelJob& j, const SourceRequest&, const DetectedSource&, const ImportOptions& options,
                 ImportReport* report) {
    return import_obj_model(j.file, *j.object_class, options, report, j.key);
}

const FolderSourceKind kKinds[] = {
    {SourceKind::LabeledPsb, "labeled-psb", detect_psb, list_psb, import_psb, psb_mapping},
    {SourceKind::PartNet, "partnet", detect_partnet, list_partnet, import_partnet, partnet_source_mapping},
    {SourceKind::Coseg, "coseg", detect_coseg, list_coseg, import_coseg, coseg_source_mapping},
    {SourceKind::GltfFolder, "gltf-folder", detect_gltf, list_gltf, import_gltf, default_source_mapping},
    {SourceKind::ObjFolder, "obj-folder", detect_obj, list_obj, import_obj, default_source_mapping},
};

}  // namespace

std::span<const FolderSourceKind> folder_source_kinds() { return kKinds; }

const FolderSourceKind& folder_source_kind(SourceKind kind) {
    for (const FolderSourceKind& k : kKinds)
        if (k.kind == kind) return k;
    throw std::logic_error(std::string("no folder source kind ") + source_kind_name(kind));
}

}  // namespace s2d::database
