#include "ui/cli/view_build.h"

#include <chrono>
#include <cstdio>
#include <memory>
#include <string>

#include "ui/cli/progress.h"

namespace s2d::cli {
namespace {
std::filesystem::path partial_dir(const std::filesystem::path& out) { return out.string() + ".partial"; }
}  // namespace

void build_views_with_progress(database::Database& db, const database::ViewBuildParams& params, const std::filesystem::path& out) {
    database::ViewBuildParams view_params = params;
    view_params.work_dir = partial_dir(out);
    database::ViewBuildReport report;
    std::unique_ptr<ProgressReporter> progress;
    std::string current;
    auto t0 = std::chrono::steady_clock::now();
    db.views = database::build_view_data(db.models, view_params, [&](const std::string& stage, size_t done, size_t total) {
        if (stage != current) {
            if (progress) progress->finish();
            progress = std::make_unique<ProgressReporter>(stage);
            current = stage;
        }
        progress->update(done, total);
    }, &report);
    if (progress) progress->finish();
    if (report.parts_reused)
        std::printf("resumed: %zu parts and %d vocabularies from %s\n", report.parts_reused, 3 - report.vocabularies_trained,
                    view_params.work_dir.string().c_str());
    double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    db.meta["stages"]["views_features_vocabularies_seconds"] = seconds;
    db.meta["views"] = {{"views", params.views},
                        {"image_size", params.normalize.size},
                        {"vocabulary_words", params.vocabulary_words},
                        {"vocabulary_samples", params.vocabulary_samples},
                        {"kmeans_iterations", params.kmeans_iterations},
                        {"line_width_px", params.contours.line_width_px},
                        {"sc_threshold", params.contours.sc_threshold},
                        {"drawing_version", contours::kDrawingVersion}};
    std::printf("views, features and vocabularies %.1f s\n", seconds);
}

void finish_view_build(const std::filesystem::path& out) {
    std::error_code ec;
    std::filesystem::remove_all(partial_dir(out), ec);
}

}  // namespace s2d::cli
