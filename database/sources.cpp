#include "database/sources.h"

#include <algorithm>
#include <cctype>
#include <map>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>

#include "database/default_database.h"
#include "database/import_gltf.h"
#include "database/import_partnet.h"
#include "engine/geometry/mesh_io.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"

namespace s2d::database {
namespace {

namespace fs = std::filesystem;

std::vector<fs::path> files_with(const fs::path& dir, std::initializer_list<const char*> extensions) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (!e.is_regular_file()) continue;
        std::string ext = e.path().extension().string();
        std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
        for (const char* want : extensions)
            if (ext == want) out.push_back(e.path());
    }
    std::sort(out.begin(), out.end());
    return out;
}

std::vector<fs::path> subfolders(const fs::path& dir) {
    std::vector<fs::path> out;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec))
        if (e.is_directory()) out.push_back(e.path());
    std::sort(out.begin(), out.end());
    return out;
}

// The class a folder's name speaks of: any word of it, singular or plural ("Large-Chairs",
// "coseg-chairs-sample", "tables", "Airplane").
std::optional<ObjectClass> class_in_name(const std::string& name) {
    std::string word;
    auto try_word = [](std::string w) -> std::optional<ObjectClass> {
        if (w.empty()) return std::nullopt;
        if (auto c = parse_class(w)) return c;
        if (w.size() > 1 && w.back() == 's')
            if (auto c = parse_class(w.substr(0, w.size() - 1))) return c;
        if (w == "plane" || w == "planes" || w == "aeroplane" || w == "aeroplanes") return ObjectClass::Airplane;
        return std::nullopt;
    };
    for (char ch : name + " ") {
        if (std::isalpha(static_cast<unsigned char>(ch))) {
            word += char(std::tolower(static_cast<unsigned char>(ch)));
            continue;
        }
        if (auto c = try_word(word)) return c;
        word.clear();
    }
    return std::nullopt;
}

// The class of a unit folder: asked for, else its own name or an ancestor's up to the source.
std::optional<ObjectClass> class_of(const fs::path& dir, const fs::path& root, std::optional<ObjectClass> asked) {
    if (asked) return asked;
    fs::path p = dir;
    for (int depth = 0; depth < 4; ++depth) {
        if (auto c = class_in_name(p.filename().string())) return c;
        if (p == root || !p.has_parent_path() || p.parent_path() == p) break;
        p = p.parent_path();
    }
    return class_in_name(fs::absolute(root).lexically_normal().filename().string());
}

bool is_psb_category(const fs::path& dir) {
    std::error_code ec;
    for (const auto& f : fs::directory_iterator(dir, ec))
        if (f.path().filename().string().ends_with("_labels.txt")) return true;
    return false;
}

// A COSEG unit: .off shapes and their .seg files, as shapes/ + gt/ or side by side.
struct CosegPair {
    fs::path shapes, segs;
};
std::optional<CosegPair> coseg_pair(const fs::path& dir) {
    if (fs::is_directory(dir / "shapes") && fs::is_directory(dir / "gt") && !files_with(dir / "shapes", {".off"}).empty() &&
        !files_with(dir / "gt", {".seg"}).empty())
        return CosegPair{dir / "shapes", dir / "gt"};
    if (!files_with(dir, {".off"}).empty() && !files_with(dir, {".seg"}).empty()) return CosegPair{dir, dir};
    return std::nullopt;
}

// The folder and up to two levels below it, breadth first, for units a predicate accepts.
std::vector<fs::path> find_units(const fs::path& root, const std::function<bool(const fs::path&)>& accept) {
    if (accept(root)) return {root};
    std::vector<fs::path> found;
    for (const fs::path& a : subfolders(root)) {
        if (accept(a)) {
            found.push_back(a);
            continue;
        }
        for (const fs::path& b : subfolders(a))
            if (accept(b)) found.push_back(b);
    }
    return found;
}

// A short account of a folder's contents, for the error that says it is no source.
std::string contents_of(const fs::path& dir) {
    std::map<std::string, int> by_extension;
    std::vector<std::string> folders;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(dir, ec)) {
        if (e.is_directory()) folders.push_back(e.path().filename().string() + "/");
        else ++by_extension[e.path().extension().empty() ? "(no extension)" : e.path().extension().string()];
    }
    std::sort(folders.begin(), folders.end());
    std::ostringstream out;
    bool first = true;
    for (const auto& [ext, n] : by_extension) {
        out << (first ? "" : ", ") << n << " " << ext << " file" << (n == 1 ? "" : "s");
        first = false;
    }
    if (!folders.empty()) {
        out << (first ? "" : ", ") << folders.size() << " folder" << (folders.size() == 1 ? "" : "s") << " (";
        for (size_t i = 0; i < folders.size() && i < 8; ++i) out << (i ? " " : "") << folders[i];
        if (folders.size() > 8) out << " ...";
        out << ")";
        first = false;
    }
    return first ? "nothing" : out.str();
}

void require_classes(const DetectedSource& d, const fs::path& root) {
    for (const SourceUnit& u : d.units)
        if (!u.object_class)
            throw std::runtime_error(u.dir.string() + ": " + source_kind_name(d.kind) + " models, but no class in the folder's name; "
                                     "name it with --class (chair, table, airplane, bird, vase, lamp)" +
                                     (u.dir == root ? "" : " or rename the folder"));
}

// A model's name (and key for orientation overrides): the source folder's name and the file's
// place in it, e.g. "Large-Chairs/shapes/12".
std::string model_key(const fs::path& root, const fs::path& file) {
    fs::path name = fs::absolute(root).lexically_normal().filename() / fs::relative(file, root).replace_extension();
    return name.lexically_normal().generic_string();
}

LabelMapping mapping_for(const SourceRequest& request, SourceKind kind) {
    if (kind == SourceKind::PartNet)
        return request.mapping.empty() ? partnet_mapping() : partnet_mapping_with(read_label_mapping(request.mapping));
    if (!request.mapping.empty()) return read_label_mapping(request.mapping);
    if (kind == SourceKind::Coseg) return coseg_mapping();
    return labeled_psb_mapping();
}

}  // namespace

const char* source_kind_name(SourceKind kind) {
    switch (kind) {
    case SourceKind::LabeledPsb: return "labeled-psb";
    case SourceKind::Coseg: return "coseg";
    case SourceKind::PartNet: return "partnet";
    case SourceKind::ObjFolder: return "obj-folder";
    case SourceKind::GltfFolder: return "gltf-folder";
    case SourceKind::Generator: return "generator";
    }
    return "?";
}

LabelMapping coseg_mapping() {
    LabelMapping m;
    m.by_class[ObjectClass::Chair] = {{"1", "back"}, {"2", "seat"}, {"3", "legs"}};
    return m;
}

DetectedSource detect_source(const SourceRequest& request) {
    DetectedSource d;
    if (request.generator) {
        d.kind = SourceKind::Generator;
        return d;
    }
    const fs::path& root = request.path;
    if (!fs::exists(root)) throw std::runtime_error(root.string() + ": no such file or folder");
    if (!fs::is_directory(root))
        throw std::runtime_error(root.string() + ": is a file; a source is a folder (a Labeled PSB, COSEG, OBJ or glTF collection)");

    // Labeled PSB: category folders holding <id>_labels.txt.
    std::vector<fs::path> categories;
    for (const fs::path& c : subfolders(root))
        if (is_psb_category(c)) categories.push_back(c);
    if (!categories.empty()) {
        d.kind = SourceKind::LabeledPsb;
        std::set<std::string> present;
        for (const fs::path& c : categories) present.insert(c.filename().string());
        auto list = [&] {
            std::string s;
            for (const std::string& p : present) s += (s.empty() ? "" : ", ") + p;
            return s;
        };
        if (!request.categories.empty()) {
            for (const std::string& want : request.categories) {
                if (!present.count(want)) throw std::runtime_error((root / want).string() + ": no such category folder (present: " + list() + ")");
                if (!parse_class(want)) throw std::runtime_error(root.string() + ": category '" + want + "' is no s2d class");
                d.units.push_back({root / want, parse_class(want), want});
            }
            return d;
        }
        for (const std::string& name : present) {
            if (auto c = parse_class(name)) d.units.push_back({root / name, c, name});
            else d.notes.push_back((root / name).string() + ": category '" + name + "' is no s2d class; skipped");
        }
        if (d.units.empty()) throw std::runtime_error(root.string() + ": a Labeled PSB folder, but none of its categories (" + list() + ") is an s2d class");
        return d;
    }

    auto take = [&](SourceKind kind, const std::vector<fs::path>& dirs) {
        d.kind = kind;
        for (const fs::path& dir : dirs) d.units.push_back({dir, class_of(dir, root, request.object_class), ""});
        require_classes(d, root);
        return d;
    };
    // PartNet before the OBJ folders: its shapes keep their meshes in objs/*.obj. The class of
    // each shape is in its meta.json, read when the source is imported.
    if (std::vector<fs::path> shapes = find_units(root, is_partnet_shape); !shapes.empty()) {
        d.kind = SourceKind::PartNet;
        for (const fs::path& dir : shapes) d.units.push_back({dir, request.object_class, ""});
        return d;
    }
    if (std::vector<fs::path> coseg = find_units(root, [](const fs::path& p) { return coseg_pair(p).has_value(); }); !coseg.empty())
        return take(SourceKind::Coseg, coseg);
    if (!files_with(root, {".glb", ".gltf"}).empty()) {
        d.kind = SourceKind::GltfFolder;
        // Each file's scene extras may name its class; the folder's name is only the fallback.
        d.units.push_back({root, class_of(root, root, std::nullopt), ""});
        return d;
    }
    if (std::vector<fs::path> obj = find_units(root, [](const fs::path& p) { return !files_with(p, {".obj"}).empty(); }); !obj.empty())
        return take(SourceKind::ObjFolder, obj);
    throw std::runtime_error(root.string() + ": not a source s2d can build from. Looked for: a Labeled PSB folder (<Category>/<id>.off "
                             "with <id>_labels.txt), a COSEG folder (shapes/*.off with gt/*.seg, or *.off beside *.seg), PartNet shape "
                             "folders (meta.json, result.json, objs/), a folder "
                             "of OBJ files whose groups name the parts, a folder of glTF/glb files whose nodes name the parts. "
                             "Found: " + contents_of(root));
}

std::vector<size_t> selected_places(const ModelSelection& selection, size_t listed) {
    if (selection.shards == 0 || selection.shard >= selection.shards)
        throw std::invalid_argument("shard " + std::to_string(selection.shard) + " of " + std::to_string(selection.shards) + " does not exist");
    std::vector<size_t> places;
    for (size_t i = selection.shard; i < listed; i += selection.shards) places.push_back(i);
    if (selection.sample && selection.sample < places.size()) {
        std::mt19937_64 rng(selection.seed);
        std::shuffle(places.begin(), places.end(), rng);
        places.resize(selection.sample);
        std::sort(places.begin(), places.end());
    }
    return places;
}

ImportedSource import_source(const SourceRequest& request, const OrientationOverrides& overrides, const AnalysisParams& analysis,
                             ImportReport* report, const std::function<void(size_t, size_t)>& progress, const ModelSelection& selection) {
    DetectedSource d = detect_source(request);
    ImportedSource out;
    out.record.kind = source_kind_name(d.kind);
    if (report) report->warnings.insert(report->warnings.end(), d.notes.begin(), d.notes.end());
    if (d.kind == SourceKind::Generator) {
        const GeneratorParams& g_params = *request.generator;
        out.listed = size_t(std::max(g_params.count, 0));
        out.places = selected_places(selection, out.listed);
        const std::string listing = "generator " + std::to_string(g_params.seed) + " " + std::to_string(g_params.count) + " " +
                                    std::to_string(g_params.coherence);
        out.listing = io::checksum({reinterpret_cast<const uint8_t*>(listing.data()), listing.size()});
        GeneratedCollection g = analyse_generated_collection(g_params, analysis, progress, selection.whole() ? nullptr : &out.places);
        out.models = std::move(g.models);
        out.styles = std::move(g.styles);
        out.record.details = {{"seed", request.generator->seed}, {"count", request.generator->count}, {"coherence", request.generator->coherence}};
        out.record.models = out.models.size();
        return out;
    }
    out.record.path = request.path.string();
    ImportOptions options;
    options.mapping = mapping_for(request, d.kind);
    options.overrides = overrides;
    options.analysis = analysis;

    // Every model file first, so they can be imported in parallel and counted for progress.
    struct Job {
        fs::path file, labels;
        ObjectClass object_class;
        std::string key;
    };
    std::vector<Job> jobs;
    std::vector<fs::path> gltf_files;
    if (d.kind == SourceKind::PartNet) {
        // Each shape's category from its meta.json, read here, so that --categories, --limit and
        // the shapes of categories s2d has no labels for are settled before any is imported.
        std::map<ObjectClass, size_t> taken;
        std::map<std::string, size_t> skipped;
        auto lower = [](std::string t) {
            std::transform(t.begin(), t.end(), t.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
            return t;
        };
        std::set<std::string> wanted;
        for (const std::string& c : request.categories) wanted.insert(lower(c));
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
                report->warnings.push_back(request.path.string() + ": " + std::to_string(n) + " PartNet shape" + (n == 1 ? "" : "s") + " of category '" +
                              category + "' skipped: s2d has no labels for it (import them as a class with --categories " + category +
                              " --class CLASS and a --mapping file)");
        if (jobs.empty()) {
            std::string found;
            for (const auto& [category, n] : skipped) found += (found.empty() ? "" : ", ") + std::to_string(n) + " " + category;
            throw std::runtime_error(request.path.string() + ": PartNet shapes, but none of a category s2d can import" +
                                     (wanted.empty() ? std::string(" (Chair, Table, Lamp, Vase)") : std::string(" among --categories")) +
                                     (found.empty() ? std::string() : "; found " + found + " (import one as a class with --categories NAME --class CLASS)"));
        }
    }
    for (const SourceUnit& u : d.units) {
        if (d.kind == SourceKind::PartNet) break;
        size_t taken = 0;
        auto room = [&] { return request.limit == 0 || taken < request.limit; };
        if (d.kind == SourceKind::LabeledPsb) {
            for (const fs::path& off : files_with(u.dir, {".off"})) {
                if (!room()) break;
                fs::path labels = off.parent_path() / (off.stem().string() + "_labels.txt");
                if (!fs::exists(labels)) {
                    if (report) report->warnings.push_back(off.string() + ": no " + labels.filename().string() + "; skipped");
                    continue;
                }
                jobs.push_back({off, labels, *u.object_class, u.category + "/" + off.stem().string()});
                ++taken;
            }
        } else if (d.kind == SourceKind::Coseg) {
            CosegPair pair = *coseg_pair(u.dir);
            for (const fs::path& off : files_with(pair.shapes, {".off"})) {
                if (!room()) break;
                fs::path seg = pair.segs / (off.stem().string() + ".seg");
                if (!fs::exists(seg)) {
                    if (report) report->warnings.push_back(off.string() + ": no " + seg.string() + "; skipped");
                    continue;
                }
                jobs.push_back({off, seg, *u.object_class, model_key(request.path, off)});
                ++taken;
            }
        } else if (d.kind == SourceKind::ObjFolder) {
            for (const fs::path& obj : files_with(u.dir, {".obj"})) {
                if (!room()) break;
                jobs.push_back({obj, {}, *u.object_class, model_key(request.path, obj)});
                ++taken;
            }
        } else {
            for (const fs::path& f : files_with(u.dir, {".glb", ".gltf"})) {
                if (!room()) break;
                gltf_files.push_back(f);
                ++taken;
            }
        }
    }

    // The source's order (one of the two lists is empty: a source is of one kind), fingerprinted,
    // then the places the selection takes.
    out.listed = jobs.size() + gltf_files.size();
    std::string listing = out.record.kind + "\n";
    for (const Job& j : jobs) listing += j.key + "\n";
    for (const fs::path& f : gltf_files) listing += fs::relative(f, request.path).generic_string() + "\n";
    out.listing = io::checksum({reinterpret_cast<const uint8_t*>(listing.data()), listing.size()});
    out.places = selected_places(selection, out.listed);
    if (!selection.whole()) {
        std::vector<Job> kept_jobs;
        std::vector<fs::path> kept_gltf;
        for (size_t i : out.places) {
            if (i < jobs.size()) kept_jobs.push_back(jobs[i]);
            else kept_gltf.push_back(gltf_files[i - jobs.size()]);
        }
        jobs = std::move(kept_jobs);
        gltf_files = std::move(kept_gltf);
    }
    const size_t total = jobs.size() + gltf_files.size();
    std::vector<Model> models(total);
    std::vector<ImportReport> reports(total);
    std::vector<std::string> errors(total);
    size_t done = 0;
#pragma omp parallel for schedule(dynamic)
    for (long long i = 0; i < (long long)total; ++i) {
        size_t k = size_t(i);
        try {
            if (k < jobs.size()) {
                const Job& j = jobs[k];
                if (d.kind == SourceKind::ObjFolder) {
                    models[k] = import_obj_model(j.file, j.object_class, options, &reports[k], j.key);
                } else if (d.kind == SourceKind::PartNet) {
                    models[k] = import_partnet_shape(read_partnet_shape(j.file), j.object_class, options, &reports[k]);
                } else {
                    geometry::Mesh probe = geometry::read_off(j.file);
                    std::vector<std::string> labels = d.kind == SourceKind::LabeledPsb
                                                          ? read_psb_labels(j.labels, probe.faces.size())
                                                          : read_coseg_labels(j.labels, probe.faces.size(), {});  // named by number
                    models[k] = import_labeled_mesh(j.file, labels, j.object_class, j.key, options, &reports[k]);
                }
            } else {
                models[k] = import_gltf_model(gltf_files[k - jobs.size()], request.object_class, options, &reports[k], d.units.front().object_class);
            }
        } catch (const std::exception& e) {
            errors[k] = e.what();
        }
#pragma omp critical
        {
            ++done;
            if (progress) progress(done, total);
        }
    }
    // The first failure in file order, so the message does not depend on thread timing.
    for (const std::string& e : errors)
        if (!e.empty()) throw std::runtime_error(e);
    if (report) {
        std::map<std::string, size_t> left_out;
        for (const ImportReport& r : reports) {
            report->warnings.insert(report->warnings.end(), r.warnings.begin(), r.warnings.end());
            for (const auto& [path, n] : r.left_out) left_out[path] += n;
        }
        // One line for the whole source: a collection of thousands of shapes has the same few.
        if (!left_out.empty()) {
            std::string list;
            for (const auto& [path, n] : left_out) list += (list.empty() ? "" : ", ") + path + " (" + std::to_string(n) + (n == 1 ? " shape)" : " shapes)");
            report->warnings.push_back(request.path.string() + ": parts no label maps, left out: " + list +
                                       "; to keep them, map their names in a --mapping file");
        }
        for (const auto& [path, n] : left_out) report->left_out[path] += n;
    }
    out.models = std::move(models);

    // A generated collection says which style each model has: keep it for evaluation.
    fs::path manifest = request.path / "collection.json";
    if (d.kind == SourceKind::GltfFolder && fs::exists(manifest)) {
        nlohmann::json c = io::read_json_file(manifest);
        const nlohmann::json entries = c.is_object() ? c.value("models", nlohmann::json::array()) : nlohmann::json::array();
        for (const auto& entry : entries)
            if (entry.is_object() && entry.contains("file") && entry["file"].is_string() && entry.contains("style"))
                out.styles[fs::path(entry["file"].get<std::string>()).stem().string()] = entry["style"];
    }
    out.record.models = out.models.size();
    return out;
}

}  // namespace s2d::database
