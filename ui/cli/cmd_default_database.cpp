// s2d default-database [--rebuild]: the embedded default database, built from the generator on
// first use (with progress) and cached; later runs load the cached file.
#include <chrono>
#include <cstdio>

#include "database/default_database.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/progress.h"

namespace s2d::cli {

std::filesystem::path default_database_path() { return cache_directory() / "default.s2db"; }

database::Database load_or_build_default_database(bool rebuild) {
    std::filesystem::path path = default_database_path();
    if (!rebuild && std::filesystem::exists(path)) {
        try {
            return database::read_database(path);
        } catch (const std::exception& e) {
            std::fprintf(stderr, "s2d: the cached default database is unusable (%s); rebuilding it\n", e.what());
        }
    }
    std::error_code ec;
    std::filesystem::create_directories(path.parent_path(), ec);
    if (ec) throw std::runtime_error(path.parent_path().string() + ": cannot create the cache folder (" + ec.message() + ")");
    ProgressReporter progress("building the default database");
    auto t0 = std::chrono::steady_clock::now();
    database::Database db = database::build_default_database({}, {}, [&](size_t d, size_t n) { progress.update(d, n); });
    progress.finish();
    db.meta["created_by"] = std::string("s2d ") + S2D_VERSION;
    db.meta["stages"] = {{"import_and_analysis_seconds", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count()}};
    database::write_database(path, db);
    return db;
}

void add_default_database_command(CLI::App& app, Action& action) {
    auto rebuild = std::make_shared<bool>(false);
    CLI::App* cmd = app.add_subcommand("default-database", "Build (on first use) and describe the embedded default database");
    cmd->add_flag("--rebuild", *rebuild, "build it again even when cached");
    cmd->callback([rebuild, &action] {
        action = [rebuild] {
            auto t0 = std::chrono::steady_clock::now();
            database::Database db = load_or_build_default_database(*rebuild);
            double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
            std::printf("%s  ready in %.0f ms\n", database::describe(db, default_database_path()).c_str(), ms);
            return 0;
        };
    });
}

}  // namespace s2d::cli
