#include "database/shards.h"

#include <algorithm>
#include <chrono>
#include <map>
#include <stdexcept>

#include "database/light_field.h"
#include "database/orientation.h"

namespace s2d::database {

VocabularySet build_vocabulary_set(const BuildRequest& request, size_t sample, const BuildProgress& progress,
                                   BuildReport* report) {
    if (request.views.views <= 0) throw std::invalid_argument("vocabularies need views (--views N, N > 0)");
    if (sample == 0) throw std::invalid_argument("a vocabulary set needs a sample of at least one model per source");
    OrientationOverrides overrides;
    if (!request.overrides.empty()) overrides = read_orientation_overrides(request.overrides);
    VocabularySet set;
    set.created_by = request.created_by;
    std::vector<Model> models;
    std::vector<uint64_t> listings;
    std::vector<size_t> listed;
    nlohmann::json sources = nlohmann::json::array();
    const ModelSelection selection{.sample = sample, .seed = request.selection.seed};
    for (const SourceRequest& source : request.sources) {
        ImportReport imported_report;
        const std::string stage = "importing a sample of " +
                                  (source.generator ? std::string("the generated collection") : source.path.string());
        ImportedSource imported = import_source(
            source, overrides, request.analysis, &imported_report,
            [&](size_t done, size_t total) {
                if (progress) progress(stage, done, total);
            },
            selection);
        if (report)
            report->warnings.insert(report->warnings.end(), imported_report.warnings.begin(),
                                    imported_report.warnings.end());
        if (imported.models.empty())
            throw std::runtime_error((source.generator ? std::string("the generator") : source.path.string()) +
                                     ": no models found");
        sources.push_back({{"path", imported.record.path},
                           {"kind", imported.record.kind},
                           {"listed", imported.listed},
                           {"sampled", imported.models.size()}});
        listings.push_back(imported.listing);
        listed.push_back(imported.listed);
        for (Model& m : imported.models) models.push_back(std::move(m));
    }
    ViewBuildReport views_report;
    set.trained = train_vocabularies(models, request.views, progress, &views_report, request.backends);
    set.collection = {{"id", collection_id(listings, listed, request.analysis)},
                      {"sources", sources},
                      {"sample", sample},
                      {"seed", request.selection.seed}};
    if (report) report->views = views_report;
    return set;
}

namespace {

std::string shard_name(const ShardRecord& r) {
    return "shard " + std::to_string(r.index) + " of " + std::to_string(r.count);
}

}  // namespace

Database merge_shards(const std::vector<std::filesystem::path>& shards, const std::string& created_by,
                      MergeReport* report) {
    const auto start = std::chrono::steady_clock::now();
    if (shards.empty()) throw std::invalid_argument("no shards to merge");
    std::vector<Database> parts;
    std::map<uint32_t, std::filesystem::path> seen;
    for (const std::filesystem::path& path : shards) {
        Database db = read_database(path);
        const std::string name = path.string();
        if (!db.meta.shard) throw std::runtime_error(name + ": not a shard (a database built without --shard K/N)");
        if (!db.views) throw std::runtime_error(name + ": a shard without views");
        if (db.light_fields.size() != db.models.size())
            throw std::runtime_error(name + ": a shard without its models' light fields");
        const ShardRecord& r = *db.meta.shard;
        if (!parts.empty()) {
            const Database& first = parts.front();
            const ShardRecord& f = *first.meta.shard;
            const std::string against = " than " + shards.front().string();
            if (r.count != f.count)
                throw std::runtime_error(name + ": " + shard_name(r) + ", but " + shards.front().string() + " is " +
                                         shard_name(f));
            if (!(db.views->params == first.views->params) || db.meta.analysis != first.meta.analysis)
                throw std::runtime_error(name + ": built with other parameters (drawing or analysis)" + against);
            if (r.vocabularies != f.vocabularies)
                throw std::runtime_error(name + ": described with other vocabularies (" + r.vocabularies + ")" +
                                         against + " (" + f.vocabularies + ")");
            if (r.collection != f.collection || db.meta.sources.size() != first.meta.sources.size())
                throw std::runtime_error(name + ": a shard of another collection (" + r.collection + ")" + against +
                                         " (" + f.collection + ")");
        }
        if (auto [at, fresh] = seen.emplace(r.index, path); !fresh)
            throw std::runtime_error(name + ": " + shard_name(r) + " again (" + at->second.string() +
                                     " is the same shard)");
        parts.push_back(std::move(db));
    }
    const ShardRecord& first = *parts.front().meta.shard;
    for (uint32_t k = 0; k < first.count; ++k)
        if (!seen.count(k))
            throw std::runtime_error("shard " + std::to_string(k) + " of " + std::to_string(first.count) +
                                     " is missing (given: " + std::to_string(shards.size()) + " shards)");

    // Every model with its words, in the collection's order: by source, then place.
    struct Entry {
        std::pair<uint32_t, size_t> place;
        size_t shard, model;
    };
    std::vector<Entry> entries;
    for (size_t s = 0; s < parts.size(); ++s)
        for (size_t m = 0; m < parts[s].models.size(); ++m) entries.push_back({parts[s].meta.shard->places[m], s, m});
    std::sort(entries.begin(), entries.end(), [](const Entry& a, const Entry& b) { return a.place < b.place; });
    for (size_t i = 1; i < entries.size(); ++i)
        if (entries[i].place == entries[i - 1].place)
            throw std::runtime_error(shards[entries[i].shard].string() + ": model " +
                                     std::to_string(entries[i].place.second) + " of source " +
                                     std::to_string(entries[i].place.first) + " is also in " +
                                     shards[entries[i - 1].shard].string());

    Database out;
    out.meta.created_by = created_by;
    out.meta.analysis = parts.front().meta.analysis;
    out.meta.vocabularies = first.vocabularies;
    out.meta.sources = parts.front().meta.sources;
    for (SourceRecord& r : out.meta.sources) r.models = 0;
    ViewData views;
    views.params = parts.front().views->params;
    views.common_view = parts.front().views->common_view;
    views.vocabularies = parts.front().views->vocabularies;
    // The shards' light fields, so the representatives need no silhouettes drawn here.
    std::vector<LightField> fields;
    for (const Entry& e : entries) {
        Database& from = parts[e.shard];
        fields.push_back(light_field_from(from.light_fields[e.model]));
        out.models.push_back(std::move(from.models[e.model]));
        views.words.push_back(std::move(from.views->words[e.model]));
        out.meta.sources[e.place.first].models += 1;
    }
    for (const Database& p : parts) {
        for (const auto& [model, style] : p.meta.styles) out.meta.styles[model] = style;
        // The work the shards did, summed (CPU time spread over machines, not a wall time).
        for (const auto& [stage, seconds] : p.meta.stage_seconds)
            if (!stage.ends_with("_cores")) out.meta.stage_seconds["shards_" + stage] += seconds;
    }
    out.views = std::move(views);
    out.meta.representatives = class_representatives(out.models, fields);
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    out.meta.stage_seconds["merge"] = seconds;
    if (report) *report = {seconds, out.models.size()};
    return out;
}

}  // namespace s2d::database
