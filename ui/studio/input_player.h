#pragma once
// Plays a scripted input (input_script.h) into the real window, one mouse state a frame: the
// state overrides the platform's in Dear ImGui, and the canvas gets it as the pointer events
// GLFW would have sent. Keys go to the studio's shortcuts; waits hold the script until the
// studio is ready; timed strokes come from a thread in real time, whatever the frame rate.
#include <atomic>
#include <deque>
#include <filesystem>
#include <functional>
#include <string>
#include <thread>
#include <vector>

#include "ui/studio/input_script.h"
#include "ui/studio/stroke_input.h"
#include "ui/studio/widgets.h"

struct GLFWwindow;

namespace s2d::studio {

// What the script sees of the studio in a frame and how it acts on it.
struct ScriptedStudio {
    const WidgetMap& widgets;                           // as laid out in the last frame
    glm::vec2 canvas_origin{0.0f};                      // window pixels
    bool session_open = false;                          // false on the waiting screen (the database still building)
    std::function<bool()> gallery_ready;                // candidates shown, no retrieval running
    std::function<void(const std::string&)> press_key;  // a shortcut by name (shortcuts.h)
    std::function<void(const std::filesystem::path&)> screenshot;  // take the next frame
    std::function<void()> quit;
    GLFWwindow* window = nullptr;
};

class InputPlayer {
public:
    // `source` names the script in errors; screenshots go to `out_dir`.
    InputPlayer(std::vector<InputEvent> events, std::filesystem::path source, std::filesystem::path out_dir,
                PointerQueue& pointer);
    ~InputPlayer();

    // This frame's share of the script; call between the platform's new frame and ImGui's.
    // A failing event ends the script: error() says which and why, and quit is called.
    void play(const ScriptedStudio& studio);
    const std::string& error() const { return error_; }

private:
    struct MouseState {
        glm::vec2 pos;
        bool down;
    };
    bool expand(const InputEvent& e, const ScriptedStudio& studio);  // false while waiting
    bool timed_strokes(const InputEvent& e, glm::vec2 origin);
    bool find_widget(const std::string& name, const ScriptedStudio& studio, WidgetRect& out);

    std::vector<InputEvent> events_;
    std::filesystem::path source_, out_dir_;
    PointerQueue& pointer_;
    size_t next_ = 0;
    std::deque<MouseState> mouse_;
    MouseState last_{{-1.0f, -1.0f}, false};
    int wait_frames_ = 0;
    std::string error_;
    std::jthread injector_;  // timed_strokes: sends pointer events in real time
    std::atomic<bool> injector_done_ = false;
};

}  // namespace s2d::studio
