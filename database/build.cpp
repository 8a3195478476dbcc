#include "database/build.h"

#include <cstdio>
#include <stdexcept>

#include "database/light_field.h"
#include "database/orientation.h"
#include "database/stage_clock.h"

namespace s2d::database {
std::filesystem::path resume_folder(const std::filesystem::path& out) { return out.string() + ".partial"; }

nlohmann::json analysis_record(const AnalysisParams& analysis) {
    return {{"model_samples", analysis.model_samples},
            {"part_samples", analysis.part_samples},
            {"symmetry_threshold", analysis.symmetry_threshold},
            {"contact_distance", analysis.contact_distance}};
}

std::string collection_id(const std::vector<uint64_t>& listings, const std::vector<size_t>& listed,
                          const AnalysisParams& analysis) {
    std::string text = analysis_record(analysis).dump() + " max_contact_points " +
                       std::to_string(analysis.max_contact_points) + " seed " + std::to_string(analysis.seed);
    // Added with the D2 pair count as a setting; said only when it is not the count every
    // earlier collection used, so their identities (and shards built under them) stay valid.
    if (analysis.d2_pairs != AnalysisParams{}.d2_pairs) text += " d2_pairs " + std::to_string(analysis.d2_pairs);
    for (size_t i = 0; i < listings.size(); ++i)
        text += "\n" + std::to_string(listings[i]) + " " + std::to_string(listed[i]);
    char hex[17];
    std::snprintf(
        hex, sizeof hex, "%016llx",
        static_cast<unsigned long long>(io::checksum({reinterpret_cast<const uint8_t*>(text.data()), text.size()})));
    return hex;
}

Database build_database(const BuildRequest& request, const std::filesystem::path& work_dir,
                        const BuildProgress& progress, BuildReport* report) {
    BuildReport local;
    BuildReport& rep = report ? *report : local;
    if (request.sources.empty()) throw std::invalid_argument("no sources to build from");
    OrientationOverrides overrides;
    if (!request.overrides.empty()) overrides = read_orientation_overrides(request.overrides);

    Database db;
    BuildMeta& meta = db.meta;
    meta.created_by = request.created_by;
    const bool sharded = request.selection.shards > 1;
    if (sharded && !request.vocabularies)
        throw std::invalid_argument(
            "a shard needs the vocabularies every shard describes with (--vocabularies V.s2dvs, made by s2d "
            "vocabularies)");
    if (request.vocabularies && request.views.views == 0)
        throw std::invalid_argument("vocabularies given for a build without views (--views 0)");
    ShardRecord shard{.index = request.selection.shard, .count = request.selection.shards};
    std::vector<uint64_t> listings;
    StageClock import_clock;
    for (const SourceRequest& source : request.sources) {
        ImportReport imported_report;
        std::string stage =
            "importing " + (source.generator ? std::string("the generated collection") : source.path.string());
        ImportedSource imported = import_source(
            source, overrides, request.analysis, &imported_report,
            [&](size_t done, size_t total) {
                if (progress) progress(stage, done, total);
            },
            request.selection);
        rep.warnings.insert(rep.warnings.end(), imported_report.warnings.begin(), imported_report.warnings.end());
        const std::string name = source.generator ? std::string("the generator") : source.path.string();
        if (imported.listed == 0 || (imported.models.empty() && !sharded))
            throw std::runtime_error(name + ": no models found");
        for (auto& [model, style] : imported.styles) meta.styles[model] = std::move(style);
        for (size_t i = 0; i < imported.models.size(); ++i) {
            db.models.push_back(std::move(imported.models[i]));
            shard.places.emplace_back(uint32_t(meta.sources.size()), imported.places[i]);
        }
        shard.listed.push_back(imported.listed);
        listings.push_back(imported.listing);
        meta.sources.push_back(imported.record);
    }
    if (db.models.empty())
        throw std::runtime_error("shard " + std::to_string(shard.index) + " of " + std::to_string(shard.count) +
                                 " has no models: the collection has fewer models than shards");
    rep.sources = meta.sources;
    meta.analysis = analysis_record(request.analysis);
    if (request.vocabularies) meta.vocabularies = vocabulary_set_id(*request.vocabularies);
    if (sharded) {
        shard.vocabularies = meta.vocabularies;
        shard.collection = collection_id(listings, shard.listed, request.analysis);
        meta.shard = std::move(shard);
    }
    import_clock.record(meta.stage_seconds, "import_and_analysis");

    StageClock light_field_clock;
    if (sharded) {
        // Kept in the shard, so that the merge compares them over the whole collection without
        // drawing every model's silhouettes again.
        const std::vector<LightField> fields = light_fields(db.models);
        meta.representatives = class_representatives(db.models, fields);
        for (const LightField& f : fields) db.light_fields.push_back(flatten(f));
    } else {
        meta.representatives = class_representatives(db.models);
    }
    light_field_clock.record(meta.stage_seconds, "light_fields");
    if (request.schedule.imported) request.schedule.imported(db.models);

    if (request.views.views > 0) {
        StageClock views_clock;
        const BuildSchedule& wanted = request.schedule;
        ViewBuildSchedule schedule{
            .wanted_group = wanted.wanted_group, .part_finished = wanted.part_finished, .stop = wanted.stop};
        if (wanted.group_ready)
            schedule.group_ready = [&](int group, const ViewData& so_far) {
                auto partial = std::make_shared<Database>();
                partial->models = db.models;  // the part database is not touched while views build
                partial->meta = db.meta;
                partial->views = so_far;
                wanted.group_ready(group, std::move(partial));
            };
        db.views = build_view_data(db.models, request.views, work_dir, progress, &rep.views, request.backends, schedule,
                                   request.vocabularies ? &request.vocabularies->trained : nullptr);
        if (rep.views.parts_reused || (rep.views.vocabularies_trained < index::kTermCount && !work_dir.empty()))
            rep.resumed_from = work_dir;
        views_clock.record(meta.stage_seconds, "views");
        for (const auto& [stage, seconds] : rep.views.stage_seconds) meta.stage_seconds[stage] = seconds;
    }
    return db;
}

Database build(const BuildRequest& request, const BuildProgress& progress, BuildReport* report) {
    if (request.out.empty()) throw std::invalid_argument("no output file to build");
    const std::filesystem::path work = resume_folder(request.out);
    Database db = build_database(request, request.views.views > 0 ? work : std::filesystem::path(), progress, report);
    write_database(request.out, db);
    std::error_code ec;
    std::filesystem::remove_all(work, ec);
    return db;
}

}  // namespace s2d::database
