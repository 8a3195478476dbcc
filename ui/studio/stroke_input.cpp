#include "ui/studio/stroke_input.h"

#include <algorithm>

namespace s2d::studio {

void PointerQueue::push(const PointerEvent& e) {
    std::lock_guard lock(mutex_);
    events_.push_back(e);
}

std::vector<PointerEvent> PointerQueue::take() {
    std::lock_guard lock(mutex_);
    std::vector<PointerEvent> out;
    out.swap(events_);
    return out;
}

void StrokeInput::add_point(glm::vec2 p, std::vector<StrokeAction>& out) {
    // Points closer than 1.5 px to the last one add nothing a drawing could show.
    if (!stroke_.empty() && glm::distance(stroke_.back(), p) < 1.5f) return;
    if (!stroke_.empty()) out.push_back({StrokeAction::Kind::Segment, stroke_.back(), p, {}});
    stroke_.push_back(p);
}

std::vector<StrokeAction> StrokeInput::feed(const std::vector<PointerEvent>& events, const CanvasArea& canvas,
                                            bool eraser) {
    std::vector<StrokeAction> out;
    for (const PointerEvent& e : events) {
        const glm::vec2 local = e.pos - canvas.origin;
        const bool inside = local.x >= 0.0f && local.y >= 0.0f && local.x < canvas.size && local.y < canvas.size;
        const glm::vec2 clamped = glm::clamp(local, glm::vec2(0.0f), glm::vec2(std::max(canvas.size - 1.0f, 0.0f)));
        switch (e.kind) {
            case PointerEvent::Kind::Press:
                if (!inside || !canvas.accepts_press || drawing_) break;
                if (eraser) {
                    out.push_back({StrokeAction::Kind::Erase, local, local, {}});
                    break;
                }
                drawing_ = true;
                stroke_.clear();
                add_point(clamped, out);
                break;
            case PointerEvent::Kind::Move:
                if (drawing_) add_point(clamped, out);
                break;
            case PointerEvent::Kind::Release:
                if (!drawing_) break;
                add_point(clamped, out);
                drawing_ = false;
                out.push_back({StrokeAction::Kind::Finished, {}, {}, std::move(stroke_)});
                stroke_.clear();
                break;
        }
    }
    return out;
}

}  // namespace s2d::studio
