#include "database/sources.h"

#include <algorithm>
#include <map>
#include <random>
#include <stdexcept>

#include "database/default_database.h"
#include "database/source_folders.h"
#include "database/source_kinds.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"

namespace s2d::database {
namespace {

namespace fs = std::filesystem;

uint64_t listing_checksum(const std::string& listing) {
    return io::checksum({reinterpret_cast<const uint8_t*>(listing.data()), listing.size()});
}

// The generator's collection: its models by index, listed by its parameters.
ImportedSource import_generated(const SourceRequest& request, const AnalysisParams& analysis,
                                const std::function<void(size_t, size_t)>& progress, const ModelSelection& selection) {
    ImportedSource out;
    out.record.kind = source_kind_name(SourceKind::Generator);
    const GeneratorParams& g_params = *request.generator;
    out.listed = size_t(std::max(g_params.count, 0));
    out.places = selected_places(selection, out.listed);
    out.listing = listing_checksum("generator " + std::to_string(g_params.seed) + " " + std::to_string(g_params.count) +
                                   " " + std::to_string(g_params.coherence));
    GeneratedCollection g =
        analyse_generated_collection(g_params, analysis, progress, selection.whole() ? nullptr : &out.places);
    out.models = std::move(g.models);
    out.styles = std::move(g.styles);
    out.record.details = {{"seed", g_params.seed}, {"count", g_params.count}, {"coherence", g_params.coherence}};
    out.record.models = out.models.size();
    return out;
}

// A generated collection written as files says which style each model has: kept for evaluation.
void read_collection_styles(const fs::path& folder, ImportedSource& out) {
    const fs::path manifest = folder / "collection.json";
    if (!fs::exists(manifest)) return;
    const nlohmann::json c = io::read_json_file(manifest);
    const nlohmann::json entries = c.is_object() ? c.value("models", nlohmann::json::array()) : nlohmann::json::array();
    for (const auto& entry : entries)
        if (entry.is_object() && entry.contains("file") && entry["file"].is_string() && entry.contains("style"))
            out.styles[fs::path(entry["file"].get<std::string>()).stem().string()] = entry["style"];
}

// Every import's warnings into the source's report, and the parts no label maps as one line for
// the whole source (a collection of thousands of shapes has the same few).
void gather_reports(const SourceRequest& request, const std::vector<ImportReport>& reports, ImportReport& report) {
    std::map<std::string, size_t> left_out;
    for (const ImportReport& r : reports) {
        report.warnings.insert(report.warnings.end(), r.warnings.begin(), r.warnings.end());
        for (const auto& [path, n] : r.left_out) left_out[path] += n;
    }
    if (!left_out.empty()) {
        std::string list;
        for (const auto& [path, n] : left_out)
            list += (list.empty() ? "" : ", ") + path + " (" + std::to_string(n) + (n == 1 ? " shape)" : " shapes)");
        report.warnings.push_back(request.path.string() + ": parts no label maps, left out: " + list +
                                  "; to keep them, map their names in a --mapping file");
    }
    for (const auto& [path, n] : left_out) report.left_out[path] += n;
}

}  // namespace

const char* source_kind_name(SourceKind kind) {
    if (kind == SourceKind::Generator) return "generator";
    return folder_source_kind(kind).name;
}

LabelMapping coseg_mapping() {
    LabelMapping m;
    m.by_class[ObjectClass::Chair] = {{"1", "back"}, {"2", "seat"}, {"3", "legs"}};
    return m;
}

DetectedSource detect_source(const SourceRequest& request) {
    if (request.generator) {
        DetectedSource d;
        d.kind = SourceKind::Generator;
        return d;
    }
    const fs::path& root = request.path;
    if (!fs::exists(root)) throw std::runtime_error(root.string() + ": no such file or folder");
    if (!fs::is_directory(root))
        throw std::runtime_error(root.string() +
                                 ": is a file; a source is a folder (a Labeled PSB, COSEG, OBJ or glTF collection)");
    for (const FolderSourceKind& kind : folder_source_kinds())
        if (std::optional<DetectedSource> d = kind.detect(request)) return *d;
    throw std::runtime_error(
        root.string() +
        ": not a source s2d can build from. Looked for: a Labeled PSB folder (<Category>/<id>.off "
        "with <id>_labels.txt), a COSEG folder (shapes/*.off with gt/*.seg, or *.off beside *.seg), PartNet shape "
        "folders (meta.json, result.json, objs/), a folder "
        "of OBJ files whose groups name the parts, a folder of glTF/glb files whose nodes name the parts. "
        "Found: " +
        contents_of(root));
}

std::vector<size_t> selected_places(const ModelSelection& selection, size_t listed) {
    if (selection.shards == 0 || selection.shard >= selection.shards)
        throw std::invalid_argument("shard " + std::to_string(selection.shard) + " of " +
                                    std::to_string(selection.shards) + " does not exist");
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

ImportedSource import_source(const SourceRequest& request, const OrientationOverrides& overrides,
                             const AnalysisParams& analysis, ImportReport* report,
                             const std::function<void(size_t, size_t)>& progress, const ModelSelection& selection) {
    const DetectedSource d = detect_source(request);
    if (report) report->warnings.insert(report->warnings.end(), d.notes.begin(), d.notes.end());
    if (d.kind == SourceKind::Generator) return import_generated(request, analysis, progress, selection);
    const FolderSourceKind& kind = folder_source_kind(d.kind);
    ImportedSource out;
    out.record.kind = kind.name;
    out.record.path = request.path.string();
    ImportOptions options;
    options.mapping = kind.mapping(request);
    options.overrides = overrides;
    options.analysis = analysis;

    // Every model first, so they can be imported in parallel and counted for progress; the
    // source's order fingerprinted, then the places the selection takes.
    std::vector<ModelJob> jobs = kind.list(request, d, report);
    out.listed = jobs.size();
    std::string listing = out.record.kind + "\n";
    for (const ModelJob& j : jobs) listing += j.key + "\n";
    out.listing = listing_checksum(listing);
    out.places = selected_places(selection, out.listed);
    if (!selection.whole()) {
        std::vector<ModelJob> kept;
        for (size_t i : out.places) kept.push_back(jobs[i]);
        jobs = std::move(kept);
    }
    std::vector<Model> models(jobs.size());
    std::vector<ImportReport> reports(jobs.size());
    std::vector<std::string> errors(jobs.size());
    size_t done = 0;
#pragma omp parallel for schedule(dynamic)
    for (long long i = 0; i < (long long)jobs.size(); ++i) {
        const size_t k = size_t(i);
        try {
            models[k] = kind.import(jobs[k], request, d, options, &reports[k]);
        } catch (const std::exception& e) {
            errors[k] = e.what();
        }
#pragma omp critical
        {
            ++done;
            if (progress) progress(done, jobs.size());
        }
    }
    // The first failure in file order, so the message does not depend on thread timing.
    for (const std::string& e : errors)
        if (!e.empty()) throw std::runtime_error(e);
    if (report) gather_reports(request, reports, *report);
    out.models = std::move(models);
    if (d.kind == SourceKind::GltfFolder) read_collection_styles(request.path, out);
    out.record.models = out.models.size();
    return out;
}

}  // namespace s2d::database
