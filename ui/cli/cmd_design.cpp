// s2d design DB --script SCRIPT.json [--script ...] --out DIR: headless design sessions driven
// by scripts (or recorded session files, replayed step by step). Writes a picture after every
// step, the design as glb, gltf and OBJ with pictures, and the session file (autosaved after
// every step, so a crash loses nothing); with several scripts each design goes to DIR/NAME
// (the script's file name without .json). DB "default" is the embedded default database: on a
// first run it builds beside the designs, each design waiting only for its own classes.
// --renderer picks who paints the shaded pictures (the Vulkan renderer or the CPU reference).
#include <atomic>
#include <chrono>
#include <cstdio>
#include <memory>
#include <optional>

#include "engine/database/store.h"
#include "engine/gpu/backend.h"
#include "engine/gpu/context.h"
#include "engine/render/shaded_gpu.h"
#include "engine/session/recovery.h"
#include "engine/session/script.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/default_database.h"
#include "ui/cli/progress.h"

namespace s2d::cli {
namespace {

struct DesignOptions {
    std::string database;
    std::vector<std::string> scripts;
    std::string out;
    bool no_pictures = false;
    std::string renderer = "auto";
    bool outlines = false;
};

// Who paints the shaded pictures: the Vulkan renderer (multisampled) or the CPU reference
// (supersampled). "auto" takes Vulkan on a GPU and the CPU on a CPU Vulkan device such as
// lavapipe, where `s2d bench`'s "shaded" row measures the CPU reference faster.
struct Painter {
    std::unique_ptr<gpu::Context> context;
    std::unique_ptr<render::ShadedRendererGpu> vulkan;
    std::unique_ptr<render::OutlinedPainter> outlined;
    render::ShadedPainter* painter = &render::cpu_painter();
    std::string name = "cpu";
};

Painter choose_painter(const std::string& renderer, const GlobalOptions& global) {
    Painter p;
    const gpu::Backend requested = gpu::parse_backend(renderer, "--renderer");
    p.context = gpu::open_device_for(requested, context_options_from_environment(global.device), "the shaded pictures");
    if (gpu::resolve_unmeasured(requested, p.context.get()) == gpu::Backend::Cpu) {
        p.context.reset();
        return p;
    }
    p.vulkan = std::make_unique<render::ShadedRendererGpu>(*p.context, VK_SAMPLE_COUNT_4_BIT);
    p.painter = p.vulkan.get();
    p.name = "vulkan (" + p.context->device_info().name + ")";
    return p;
}

// The classes a script designs in, in order (a script that names none designs a chair, the
// session's first state).
std::vector<database::ObjectClass> script_classes(const nlohmann::json& steps) {
    std::vector<database::ObjectClass> out;
    for (const nlohmann::json& step : steps)
        if (step.is_object() && step.value("op", "") == "class" && step.contains("class") && step["class"].is_string())
            if (std::optional<database::ObjectClass> c = database::parse_class(step["class"].get<std::string>()))
                out.push_back(*c);
    if (out.empty()) out.push_back(database::ObjectClass::Chair);
    return out;
}

struct Design {
    std::string script;
    nlohmann::json steps;
    std::vector<database::ObjectClass> classes;
    std::filesystem::path out;
};

void run_one(const Design& d, const retrieval::RetrievalIndex& index, bool pictures, render::ShadedPainter& painter) {
    session::SessionOptions options;
    options.autosave = d.out / "session.json.autosave";
    // An earlier run into this folder that was killed before its end left its work in the
    // autosave this run is about to overwrite: kept under a name of its own, and offered.
    if (std::optional<session::RecoveredSession> r =
            session::keep_unsaved_autosave(options.autosave, d.out / "session.json"))
        std::printf(
            "design: an earlier run into %s ended unsaved; its %zu steps are kept in %s (replay them with `s2d design "
            "DATABASE "
            "--script %s --out FOLDER`)\n",
            d.out.string().c_str(), r->steps, r->path.string().c_str(), r->path.string().c_str());
    session::Session s(index, options);
    session::ScriptOptions so;
    so.out_dir = d.out;
    so.step_pictures = pictures;
    so.painter = &painter;
    // A line per step, out at once: whoever watches (or kills) the run sees where it is.
    so.log = [](const std::string& line) {
        std::printf("%s\n", line.c_str());
        std::fflush(stdout);
    };
    try {
        session::run_script(s, d.steps, std::filesystem::path(d.script).parent_path(), so);
    } catch (const session::SessionError& e) {
        // Name the script; what was done up to the failing step is in the autosave.
        throw std::runtime_error(d.script + ": " + e.what() + " (the session up to there is in " +
                                 options.autosave.string() + ")");
    }
    s.save(d.out / "session.json");
    if (!s.state().design.parts.empty()) session::export_all(s, d.out, "design", painter);
    std::printf(
        "design: %zu parts; wrote %s/design.{glb,gltf,obj}, design-shaded.png, design-lines.png, session.json%s\n",
        s.state().design.parts.size(), d.out.string().c_str(), pictures ? ", steps/*.png" : "");
}

int run_design(const DesignOptions& o, const GlobalOptions& global) {
    Painter painter = choose_painter(o.renderer, global);
    if (o.outlines) {
        painter.outlined = std::make_unique<render::OutlinedPainter>(*painter.painter);
        painter.painter = painter.outlined.get();
        painter.name += ", with outlines";
    }
    // Every script is read (and every folder made) before anything long starts.
    std::vector<Design> designs;
    for (const std::string& script : o.scripts) {
        Design d{script, session::read_script(script), {}, o.out};
        d.classes = script_classes(d.steps);
        if (o.scripts.size() > 1) d.out /= std::filesystem::path(script).stem();
        prepare_output_dir(d.out);
        designs.push_back(std::move(d));
    }
    auto t0 = std::chrono::steady_clock::now();
    // The default database may still be building: its bars show until the first design starts.
    auto quiet = std::make_shared<std::atomic<bool>>(false);
    auto bars = std::make_shared<StageProgress>();
    std::unique_ptr<database::GrowingDatabase> growing =
        o.database == "default"
            ? open_default_database(designs.front().classes.front(),
                                    [quiet, bars](const std::string& stage, size_t done, size_t total) {
                                        if (!*quiet) (*bars)(stage, done, total);
                                    })
            : database::finished_database(database::read_database(o.database));
    std::shared_ptr<const database::Database> db;
    std::unique_ptr<retrieval::RetrievalIndex> index;
    for (size_t i = 0; i < designs.size(); ++i) {
        std::shared_ptr<const database::Database> newest;
        for (database::ObjectClass c : designs[i].classes)
            newest = growing->wait_for(c);  // each covers the ones before
        if (i + 1 < designs.size())
            growing->prefer(designs[i + 1].classes.front());  // the build goes on with the next one's
        if (i == 0) {
            *quiet = true;
            bars->finish();
        }
        if (newest != db) {
            if (!newest->views)
                throw std::runtime_error(o.database +
                                         ": has no views to match sketches against (build it with --views N)");
            index.reset();
            db = newest;
            index = std::make_unique<retrieval::RetrievalIndex>(*db);
            std::string still_building =
                growing->status().complete ? "" : " (the rest of the database is still building)";
            std::printf("database %s: %zu models, ready after %.0f ms%s\n", o.database.c_str(), db->models.size(),
                        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count(),
                        still_building.c_str());
        }
        if (i == 0) std::printf("pictures painted by %s\n", painter.name.c_str());
        run_one(designs[i], *index, !o.no_pictures, *painter.painter);
    }
    if (std::string summary = unfinished_build_summary(*growing); !summary.empty())
        std::printf("%s\n", summary.c_str());
    return 0;
}

}  // namespace

void add_design_command(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<DesignOptions>();
    CLI::App* cmd = app.add_subcommand("design", "Run headless design sessions from scripts or recorded sessions");
    cmd->add_option("database", o->database, ".s2db built with views, or \"default\" for the embedded default database")
        ->required();
    cmd->add_option(
           "--script", o->scripts,
           "design script (s2d-design-script) or session file (s2d-session) to replay; repeat for several designs")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", o->out,
                    "folder for the pictures, the exports and the session file (with several scripts: one folder each "
                    "inside it)")
        ->required();
    cmd->add_flag("--no-pictures", o->no_pictures, "skip the picture after every step");
    cmd->add_option("--renderer", o->renderer,
                    "who paints the shaded pictures: auto (Vulkan on a GPU, the CPU on lavapipe), vulkan, cpu")
        ->capture_default_str();
    cmd->add_flag("--outlines", o->outlines, "draw silhouette and occluding-edge outlines on the shaded pictures");
    cmd->callback([o, &global, &action] { action = [o, &global] { return run_design(*o, global); }; });
}

}  // namespace s2d::cli
