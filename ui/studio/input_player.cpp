#include "ui/studio/input_player.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include <GLFW/glfw3.h>
#include <imgui.h>

namespace s2d::studio {

InputPlayer::InputPlayer(std::vector<InputEvent> events, std::filesystem::path source, std::filesystem::path out_dir,
                         PointerQueue& pointer)
    : events_(std::move(events)), source_(std::move(source)), out_dir_(std::move(out_dir)), pointer_(pointer) {}

InputPlayer::~InputPlayer() = default;  // the injector thread is asked to stop and joined

void InputPlayer::play(const ScriptedStudio& studio) {
    if (mouse_.empty()) {
        if (next_ >= events_.size() || !error_.empty()) return;
        if (!expand(events_[next_], studio)) return;  // still waiting
        ++next_;
        if (mouse_.empty()) return;
    }
    const MouseState m = mouse_.front();
    mouse_.pop_front();
    ImGuiIO& io = ImGui::GetIO();
    io.MousePos = {m.pos.x, m.pos.y};
    io.MouseDown[0] = m.down;
    if (m.pos != last_.pos) pointer_.push({PointerEvent::Kind::Move, m.pos});
    if (m.down != last_.down) pointer_.push({m.down ? PointerEvent::Kind::Press : PointerEvent::Kind::Release, m.pos});
    last_ = m;
}

// False while the widget is not there yet: the studio's widgets come with the session, and one
// may appear in a frame or two; after 120 frames with the session open it is an error.
bool InputPlayer::find_widget(const std::string& name, const ScriptedStudio& studio, WidgetRect& out) {
    const auto it = studio.widgets.find(name);
    if (it == studio.widgets.end()) {
        if (!studio.session_open || ++wait_frames_ < 120) return false;
        throw std::runtime_error("no widget named '" + name + "'");
    }
    wait_frames_ = 0;
    out = it->second;
    return true;
}

bool InputPlayer::timed_strokes(const InputEvent& e, glm::vec2 origin) {
    // Started once; done when the thread has sent the last release.
    if (!injector_.joinable()) {
        injector_done_ = false;
        injector_ = std::jthread([this, e, origin](std::stop_token stop) {
            for (const std::vector<glm::vec2>& stroke : e.strokes) {
                pointer_.push({PointerEvent::Kind::Move, origin + stroke.front()});
                pointer_.push({PointerEvent::Kind::Press, origin + stroke.front()});
                for (glm::vec2 p : stroke) {
                    if (stop.stop_requested()) return;
                    std::this_thread::sleep_for(std::chrono::milliseconds(e.point_ms));
                    pointer_.push({PointerEvent::Kind::Move, origin + p});
                }
                pointer_.push({PointerEvent::Kind::Release, origin + stroke.back()});
                std::this_thread::sleep_for(std::chrono::milliseconds(e.gap_ms));
            }
            injector_done_ = true;
        });
        return false;
    }
    if (!injector_done_) return false;
    injector_.join();
    return true;
}

bool InputPlayer::expand(const InputEvent& e, const ScriptedStudio& studio) {
    using Kind = InputEvent::Kind;
    // On the waiting screen only clicks, pauses, pictures and window events can happen; the
    // rest waits for the session.
    const bool needs_session = e.kind == Kind::Draw || e.kind == Kind::TimedStrokes || e.kind == Kind::DragDesign ||
                               e.kind == Kind::Key || e.kind == Kind::Wait;
    if (!studio.session_open && needs_session) return false;
    try {
        WidgetRect w;
        switch (e.kind) {
            case Kind::Hover:
                if (!find_widget(e.name, studio, w)) return false;
                for (int i = 0; i < 10; ++i) mouse_.push_back({w.centre(), false});
                return true;
            case Kind::Click:
                if (!find_widget(e.name, studio, w)) return false;
                mouse_.push_back({w.centre(), false});
                mouse_.push_back({w.centre(), true});
                mouse_.push_back({w.centre(), false});
                mouse_.push_back({w.centre(), false});
                return true;
            case Kind::Draw: {
                const glm::vec2 o = studio.canvas_origin;
                mouse_.push_back({o + e.points.front(), false});
                for (glm::vec2 p : e.points) mouse_.push_back({o + p, true});
                mouse_.push_back({o + e.points.back(), false});
                return true;
            }
            case Kind::TimedStrokes: return timed_strokes(e, studio.canvas_origin);
            case Kind::DragDesign: {
                const auto it = studio.widgets.find("design");
                if (it == studio.widgets.end()) return false;
                const glm::vec2 c = it->second.centre();
                mouse_.push_back({c, false});
                for (int i = 0; i <= 10; ++i) mouse_.push_back({c + e.delta * (float(i) / 10.0f), true});
                mouse_.push_back({c + e.delta, false});
                return true;
            }
            case Kind::Key: studio.press_key(e.name); return true;
            case Kind::Wait: {
                const bool ready = studio.gallery_ready();
                if (!ready && ++wait_frames_ > 3000)
                    throw std::runtime_error("the gallery did not fill in 3000 frames");
                if (ready) wait_frames_ = 0;
                return ready;
            }
            case Kind::WaitFrames:
                if (++wait_frames_ < e.frames) return false;
                wait_frames_ = 0;
                return true;
            case Kind::Screenshot: studio.screenshot(out_dir_ / (e.name + ".png")); return true;
            case Kind::Resize: glfwSetWindowSize(studio.window, e.size.x, e.size.y); return true;
            case Kind::Minimize: glfwIconifyWindow(studio.window); return true;
            case Kind::Restore: glfwRestoreWindow(studio.window); return true;
            case Kind::Quit: studio.quit(); return true;
        }
    } catch (const std::exception& ex) {
        error_ = source_.string() + ": event " + std::to_string(next_ + 1) + ": " + ex.what();
        std::fprintf(stderr, "s2d studio: %s\n", error_.c_str());
        studio.quit();
    }
    return true;
}

}  // namespace s2d::studio
