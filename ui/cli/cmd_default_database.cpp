// s2d default-database [--rebuild] [--views N]: the embedded default database, built from the
// generator on first use (with progress; resumable after a kill) and cached; later runs load
// the cached file. Built with the paper's parameters (169 views, 2500 words) unless told
// otherwise; a cached database built with other view parameters is rebuilt.
#include <chrono>
#include <cstdio>
#include <optional>

#include "database/build.h"
#include "database/progressive_build.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/default_database.h"
#include "ui/cli/progress.h"

namespace s2d::cli {

std::filesystem::path default_database_path() { return cache_directory() / "default.s2db"; }

namespace {

// The cached file when it is usable and drawn with `views` (views.views == 0: any), else
// nullopt, saying why on stderr when it is there but unusable.
std::optional<database::Database> cached_default_database(const database::ViewBuildParams& views) {
    std::filesystem::path path = default_database_path();
    if (!std::filesystem::exists(path)) return std::nullopt;
    try {
        database::Database db = database::read_database(path);
        // Every parameter of the drawings is stored, so any difference is seen (drawing
        // rules, view count, vocabularies, Gabor bank, ...).
        if (views.views == 0 || (db.views && db.views->params == views)) return db;
        std::fprintf(
            stderr,
            "s2d: the cached default database was drawn with other view parameters or drawing rules; rebuilding it\n");
    } catch (const std::exception& e) {
        std::fprintf(stderr, "s2d: the cached default database is unusable (%s); rebuilding it\n", e.what());
    }
    return std::nullopt;
}

database::BuildRequest default_database_request(const database::ViewBuildParams& views) {
    std::filesystem::path path = default_database_path();
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec)
        throw std::runtime_error(path.parent_path().string() + ": cannot create the cache folder (" + ec.message() +
                                 ")");
    database::BuildRequest request;
    request.sources.push_back({.generator = database::GeneratorParams{}});
    request.views = views;
    request.created_by = std::string("s2d ") + S2D_VERSION;
    request.out = path;
    return request;
}

}  // namespace

database::Database load_or_build_default_database(bool rebuild, const database::ViewBuildParams& views) {
    if (!rebuild)
        if (std::optional<database::Database> db = cached_default_database(views)) return std::move(*db);
    StageProgress progress;
    database::BuildReport report;
    database::Database db = database::build(default_database_request(views), std::ref(progress), &report);
    progress.finish();
    if (!report.resumed_from.empty())
        std::printf("resumed: %zu parts and %d vocabularies from %s\n", report.views.parts_reused,
                    index::kTermCount - report.views.vocabularies_trained, report.resumed_from.string().c_str());
    return db;
}

std::unique_ptr<database::GrowingDatabase> open_default_database(
    database::ObjectClass first, std::function<void(const std::string&, size_t, size_t)> progress) {
    const database::ViewBuildParams views;
    if (std::optional<database::Database> db = cached_default_database(views))
        return database::finished_database(std::move(*db));
    return std::make_unique<database::ProgressiveBuild>(default_database_request(views), first, std::move(progress));
}

std::string unfinished_build_summary(const database::GrowingDatabase& db) {
    database::BuildStatus status = db.status();
    if (status.complete) return {};
    std::string usable;
    for (database::ObjectClass c : database::kAllClasses)
        if (db.ready_for(c)) usable += std::string(usable.empty() ? "" : ", ") + database::class_name(c);
    return "default database: " + (usable.empty() ? std::string("no class") : usable) +
           " usable so far; the build stops here and the next run goes on where it stopped (" +
           database::resume_folder(default_database_path()).string() + ")";
}

void add_default_database_command(CLI::App& app, Action& action) {
    auto rebuild = std::make_shared<bool>(false);
    auto views = std::make_shared<database::ViewBuildParams>();
    CLI::App* cmd =
        app.add_subcommand("default-database", "Build (on first use) and describe the embedded default database");
    cmd->add_flag("--rebuild", *rebuild, "build it again even when cached");
    cmd->add_option("--views", views->views, "view-sphere directions per part (0: models only)")->capture_default_str();
    cmd->add_option("--vocab", views->vocabulary_words, "words per vocabulary")->capture_default_str();
    cmd->callback([rebuild, views, &action] {
        action = [rebuild, views] {
            auto t0 = std::chrono::steady_clock::now();
            database::Database db = load_or_build_default_database(*rebuild, *views);
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::printf("%s  ready in %.0f ms\n", database::describe(db, default_database_path()).c_str(), ms);
            return 0;
        };
    });
}

}  // namespace s2d::cli
