#pragma once
// The interactive studio (paper, Figure "interface"): GLFW + Dear ImGui on the engine's Vulkan
// device. Left, the canvas: the class's reference model as a light line drawing to sketch
// over, and the strokes; middle, the design, shaded, orbited by dragging (which also turns
// the canvas and the view the sketch is matched from); right, the gallery: candidates while
// sketching (retrieved off the UI thread as the user draws), suggestions after a placement.
// Everything the user does is a session step (engine/session), so undo and redo cover all of
// it, the session autosaves, and a saved session replays through `s2d design`.
#include <filesystem>
#include <string>

#include "engine/database/growing_database.h"
#include "engine/gpu/context.h"

namespace s2d::studio {

struct StudioOptions {
    // Built with views, or still building (the first run's default database): the studio
    // opens at once and shows each class's progress; retrieval for a class waits for its group.
    database::GrowingDatabase* db = nullptr;
    gpu::ContextOptions context;        // device choice and validation (surface support is added)
    std::filesystem::path out_dir;      // exports, saved sessions, screenshots
    std::filesystem::path input;        // scripted input (input_script.h); empty: interactive
    std::filesystem::path session;      // open this saved session at start
    std::filesystem::path frame_stats;  // write frame-time statistics (JSON) here at exit
    int width = 1280, height = 800;
    int bench_strokes = 0;  // start with this many strokes on the canvas (frame-rate measurement)
    int bench_frames = 0;   // with bench_strokes: quit after this many frames
    int slow_frame_ms = 0;  // make every frame at least this long (tests: input under load)
};

// Returns the process exit code. Throws std::runtime_error for a missing display and other
// start-up failures, with a message that says what to do.
int run_studio(const StudioOptions& options);

}  // namespace s2d::studio
