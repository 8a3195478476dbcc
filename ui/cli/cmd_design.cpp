// s2d design DB --script SCRIPT.json --out DIR: a headless design session driven by a script
// (or a recorded session file, replayed step by step). Writes a picture after every step,
// the design as glb, gltf and OBJ with pictures, and the session file (autosaved after every
// step, so a crash loses nothing). DB "default" is the embedded default database.
#include <chrono>
#include <cstdio>

#include "engine/database/store.h"
#include "engine/session/script.h"
#include "ui/cli/commands.h"
#include "ui/cli/config.h"
#include "ui/cli/default_database.h"

namespace s2d::cli {
namespace {

struct DesignOptions {
    std::string database;
    std::string script;
    std::string out;
    bool no_pictures = false;
};

int run_design(const DesignOptions& o) {
    prepare_output_dir(o.out);
    nlohmann::json steps = session::read_script(o.script);
    auto t0 = std::chrono::steady_clock::now();
    database::Database db = o.database == "default" ? load_or_build_default_database(false) : database::read_database(o.database);
    if (!db.views) throw std::runtime_error(o.database + ": has no views to match sketches against (build it with --views N)");
    retrieval::RetrievalIndex index(db);
    std::printf("database %s: %zu models, ready in %.0f ms\n", o.database.c_str(), db.models.size(),
                std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    std::filesystem::path out(o.out);
    session::SessionOptions options;
    options.autosave = out / "session.json.autosave";
    session::Session s(index, options);
    session::ScriptOptions so;
    so.out_dir = out;
    so.step_pictures = !o.no_pictures;
    so.log = [](const std::string& line) { std::printf("%s\n", line.c_str()); };
    try {
        session::run_script(s, steps, std::filesystem::path(o.script).parent_path(), so);
    } catch (const session::SessionError& e) {
        // Name the script; what was done up to the failing step is in the autosave.
        throw std::runtime_error(o.script + ": " + e.what() + " (the session up to there is in " + options.autosave.string() + ")");
    }
    s.save(out / "session.json");
    if (!s.state().design.parts.empty()) session::export_all(s, out, "design");
    std::printf("design: %zu parts; wrote %s/design.{glb,gltf,obj}, design-shaded.png, design-lines.png, session.json%s\n",
                s.state().design.parts.size(), o.out.c_str(), o.no_pictures ? "" : ", steps/*.png");
    return 0;
}

}  // namespace

void add_design_command(CLI::App& app, Action& action) {
    auto o = std::make_shared<DesignOptions>();
    CLI::App* cmd = app.add_subcommand("design", "Run a headless design session from a script or a recorded session");
    cmd->add_option("database", o->database, ".s2db built with views, or \"default\" for the embedded default database")->required();
    cmd->add_option("--script", o->script, "design script (s2d-design-script) or session file (s2d-session) to replay")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", o->out, "folder for the pictures, the exports and the session file")->required();
    cmd->add_flag("--no-pictures", o->no_pictures, "skip the picture after every step");
    cmd->callback([o, &action] { action = [o] { return run_design(*o); }; });
}

}  // namespace s2d::cli
