#include "database/build.h"

#include <chrono>
#include <stdexcept>

#include "database/light_field.h"
#include "database/orientation.h"

namespace s2d::database {
namespace {
double seconds_since(std::chrono::steady_clock::time_point t0) {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
}
}  // namespace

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
    auto t0 = std::chrono::steady_clock::now();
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
    meta.stage_seconds["import_and_analysis"] = seconds_since(t0);

    auto t_lfd = std::chrono::steady_clock::now();
    meta.representatives = class_representatives(db.models);
    meta.stage_seconds["light_fields"] = seconds_since(t_lfd);

    if (request.views.views > 0) {
        auto t_views = std::chrono::steady_clock::now();
        db.views = build_view_data(db.models, request.views, work_dir, progress, &rep.views, request.backends);
        if (rep.views.parts_reused || (rep.views.vocabularies_trained < index::kTermCount && !work_dir.empty())) rep.resumed_from = work_dir;
        meta.stage_seconds["views"] = seconds_since(t_views);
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
