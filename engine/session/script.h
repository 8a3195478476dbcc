#pragma once
// Design scripts: a headless design session driven by a list of steps, what `s2d design`
// runs and what the bundled demos are. A script is
//   {"format": "s2d-design-script", "version": 1, "steps": [...]}
// whose steps are session steps (session.h) plus these:
//   {"op": "undo"}, {"op": "redo"}
//   {"op": "strokes", "file": "strokes.json"}        strokes from an s2d-strokes file
//   {"op": "trace", "label": "back", "model": NAME?, "scale": 1.0, "offset": [dx, dy], "seed": 1}
//        strokes drawn over a part as a person would over-sketch it: by default the
//        reference model's part of that label (the shadow under the canvas), else the named
//        model's; each traced stroke is recorded as a stroke step
//   {"op": "export", "name": "chair"}                NAME.glb, NAME.gltf, NAME.obj and pictures
// A session file (format "s2d-session") runs as a script too: it is replayed step by step.
#include <filesystem>
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/render/shaded_painter.h"
#include "engine/session/session.h"

namespace s2d::session {

// Reads a script or a session file as a list of steps; throws SessionError naming the file.
nlohmann::json read_script(const std::filesystem::path& path);

struct ScriptOptions {
    std::filesystem::path out_dir;             // pictures and exports go here
    bool step_pictures = true;                 // OUT/steps/NNN-OP.png after every step
    render::ShadedPainter* painter = nullptr;  // who draws the shaded pictures (nullptr: render::cpu_painter())
    std::function<void(const std::string&)> log = [](const std::string&) {};
};

// Runs every step in order; throws SessionError naming the step that failed.
void run_script(Session& session, const nlohmann::json& steps, const std::filesystem::path& base_dir,
                const ScriptOptions& options);

// Writes NAME.glb, NAME.gltf, NAME.obj, NAME-shaded.png (four views) and NAME-lines.png.
void export_all(const Session& session, const std::filesystem::path& dir, const std::string& name,
                render::ShadedPainter& painter = render::cpu_painter());
// The same from a copy of a state (the studio exports on a worker while the session goes on).
void export_all(const database::Database& db, const SessionState& state, const std::filesystem::path& dir,
                const std::string& name, render::ShadedPainter& painter = render::cpu_painter());

}  // namespace s2d::session
