#pragma once
// Where each named widget lay in the last frame (window pixels): the panels record them and the
// scripted input clicks and hovers by name.
#include <functional>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

namespace s2d::studio {

struct WidgetRect {
    glm::vec2 lo{0.0f}, hi{0.0f};
    glm::vec2 centre() const { return 0.5f * (lo + hi); }
};

using WidgetMap = std::map<std::string, WidgetRect>;

// What widgets ask for, run after the frame's UI is built: no step changes the session while
// the UI still reads the state it started from.
using DeferredActions = std::vector<std::function<void()>>;

}  // namespace s2d::studio
