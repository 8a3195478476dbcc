#include "database/build.h"

#include <stdexcept>

#include "database/light_field.h"
#include "database/orientation.h"
#include "database/stage_clock.h"

namespace s2d::database {
std::filesystem::path resume_folder(const std::filesystem::path& out) { return out.string() + ".partial"; }

Database build_database(const BuildRequest& request, const std::filesystem::path& work_dir, const BuildProgress& progress,
                        BuildReport* report) {
    BuildReport local;
    BuildReport& rep = report ? *report : local;
    if (request.sources.empty()) throw std::invalid_argument("no sources to build from");
    OrientationOverrides overrides;
    if (!request.overrides.empty()) overrides = read_orientation_overrides(request.overrides);

    Database db;
    BuildMeta& meta = db.meta;
    meta.created_by = request.created_by;
    StageClock import_clock;
    for (const SourceRequest& source : request.sources) {
        ImportReport imported_report;
        std::string stage = "importing " + (source.generator ? std::string("the generated collection") : source.path.string());
        ImportedSource imported = import_source(source, overrides, request.analysis, &imported_report, [&](size_t done, size_t total) {
            if (progress) progress(stage, done, total);
        });
        rep.warnings.insert(rep.warnings.end(), imported_report.warnings.begin(), imported_report.warnings.end());
        if (imported.models.empty()) throw std::runtime_error((source.generator ? std::string("the generator") : source.path.string()) + ": no models found");
        for (auto& [name, style] : imported.styles) meta.styles[name] = std::move(style);
        for (Model& m : imported.models) db.models.push_back(std::move(m));
        meta.sources.push_back(imported.record);
    }
    rep.sources = meta.sources;
    meta.analysis = {{"model_samples", request.analysis.model_samples},
                     {"part_samples", request.analysis.part_samples},
                     {"symmetry_threshold", request.analysis.symmetry_threshold},
                     {"contact_distance", request.analysis.contact_distance}};
    import_clock.record(meta.stage_seconds, "import_and_analysis");

    StageClock light_field_clock;
    meta.representatives = class_representatives(db.models);
    light_field_clock.record(meta.stage_seconds, "light_fields");
    if (request.schedule.imported) request.schedule.imported(db.models);

    if (request.views.views > 0) {
        StageClock views_clock;
        const BuildSchedule& wanted = request.schedule;
        ViewBuildSchedule schedule{.wanted_group = wanted.wanted_group, .part_finished = wanted.part_finished, .stop = wanted.stop};
        if (wanted.group_ready)
            schedule.group_ready = [&](int group, const ViewData& so_far) {
                auto partial = std::make_shared<Database>();
                partial->models = db.models;  // the part database is not touched while views build
                partial->meta = db.meta;
                partial->views = so_far;
                wanted.group_ready(group, std::move(partial));
            };
        db.views = build_view_data(db.models, request.views, work_dir, progress, &rep.views, request.backends, schedule);
        if (rep.views.parts_reused || (rep.views.vocabularies_trained < index::kTermCount && !work_dir.empty())) rep.resumed_from = work_dir;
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
