#pragma once
// Strokes from pointer events, not from the frame's mouse state: every cursor position and
// every button press and release goes through here in the order it happened (GLFW's
// callbacks, the scripted input and the timed-stroke injector all feed the same queue), so a
// stroke's shape does not depend on the frame rate, and a press and release inside one frame
// still make a stroke.
#include <mutex>
#include <vector>

#include <glm/glm.hpp>

namespace s2d::studio {

struct PointerEvent {
    enum class Kind { Move, Press, Release } kind = Kind::Move;
    glm::vec2 pos{0.0f};  // window pixels
};

// Where events wait between frames; pushed from any thread.
class PointerQueue {
public:
    void push(const PointerEvent& e);
    std::vector<PointerEvent> take();

private:
    std::mutex mutex_;
    std::vector<PointerEvent> events_;
};

struct CanvasArea {
    glm::vec2 origin{0.0f};     // window pixels of the canvas's top-left corner
    float size = 0.0f;          // its side in pixels (canvas pixels are window pixels)
    bool accepts_press = true;  // false while a window lies over it (help)
};

// What the canvas makes of the events, in order.
struct StrokeAction {
    enum class Kind { Segment, Finished, Erase } kind;
    glm::vec2 a{0.0f}, b{0.0f};     // Segment: a new piece of the current stroke (canvas pixels); Erase: at a
    std::vector<glm::vec2> points;  // Finished: the whole stroke
};

class StrokeInput {
public:
    // `eraser`: a press erases instead of starting a stroke.
    std::vector<StrokeAction> feed(const std::vector<PointerEvent>& events, const CanvasArea& canvas, bool eraser);
    bool drawing() const { return drawing_; }
    const std::vector<glm::vec2>& current() const { return stroke_; }

private:
    void add_point(glm::vec2 p, std::vector<StrokeAction>& out);
    bool drawing_ = false;
    std::vector<glm::vec2> stroke_;
};

}  // namespace s2d::studio
