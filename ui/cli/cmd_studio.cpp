// s2d studio [DB]: the interactive studio (ui/studio). Without a display it says so and points
// to the headless design session.
#include <cstdio>

#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/default_database.h"
#include "ui/studio/studio.h"

namespace s2d::cli {
namespace {

struct StudioCliOptions {
    std::string database = "default";
    std::string out;
    std::string input;
    std::string session;
    std::string frame_stats;
    std::string size = "1280x800";
    int bench_strokes = 0, bench_frames = 0, slow_frames = 0;
};

int run(const StudioCliOptions& o, const GlobalOptions& global) {
    studio::StudioOptions so;
    if (std::sscanf(o.size.c_str(), "%dx%d", &so.width, &so.height) != 2 || so.width < 320 || so.height < 240)
        throw std::invalid_argument("--size '" + o.size + "': expected WIDTHxHEIGHT, at least 320x240");
    so.out_dir = o.out.empty() ? cache_directory() / "studio" : std::filesystem::path(o.out);
    prepare_output_dir(so.out_dir);
    so.input = o.input;
    so.session = o.session;
    so.frame_stats = o.frame_stats;
    so.bench_strokes = o.bench_strokes;
    so.bench_frames = o.bench_frames;
    so.slow_frame_ms = o.slow_frames;
    so.context = context_options_from_environment(global.device);
    // Fail on a missing display before the database loads (which may take a while the first time).
    if (!std::getenv("DISPLAY") && !std::getenv("WAYLAND_DISPLAY")) return studio::run_studio(so);
    // The default database opens at once even on a first run: it builds beside the studio,
    // which shows its progress (stopped at exit; the next run goes on from there).
    std::unique_ptr<database::GrowingDatabase> db;
    if (o.database == "default") {
        db = open_default_database(database::ObjectClass::Chair);
    } else {
        database::Database file = database::read_database(o.database);
        if (!file.views)
            throw std::runtime_error(o.database + ": has no views to match sketches against (build it with --views N)");
        db = database::finished_database(std::move(file));
    }
    so.db = db.get();
    int code = studio::run_studio(so);
    if (std::string summary = unfinished_build_summary(*db); !summary.empty()) std::printf("%s\n", summary.c_str());
    return code;
}

}  // namespace

void add_studio_command(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<StudioCliOptions>();
    CLI::App* cmd = app.add_subcommand("studio", "The interactive studio: sketch, browse, assemble (needs a display)");
    cmd->add_option("database", o->database, ".s2db built with views, or \"default\"")->capture_default_str();
    cmd->add_option("--out", o->out, "folder for exports, saved sessions and screenshots (default: the cache folder)");
    cmd->add_option("--input", o->input, "play a scripted input (s2d-studio-input) into the window")
        ->check(CLI::ExistingFile);
    cmd->add_option("--session", o->session, "open a saved session (studio or s2d design)")->check(CLI::ExistingFile);
    cmd->add_option("--frame-stats", o->frame_stats, "write frame-time statistics (JSON) here at exit");
    cmd->add_option("--size", o->size, "window size")->capture_default_str();
    cmd->add_option("--bench-strokes", o->bench_strokes,
                    "start with this many strokes and a design of the reference's parts");
    cmd->add_option("--bench-frames", o->bench_frames, "quit after this many frames");
    cmd->add_option("--slow-frames", o->slow_frames,
                    "make every frame at least this many milliseconds (input under load)")
        ->check(CLI::Range(0, 1000));
    cmd->callback([o, &global, &action] { action = [o, &global] { return run(*o, global); }; });
}

}  // namespace s2d::cli
