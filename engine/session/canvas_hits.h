#pragma once
// What a point or a stroke on the canvas refers to: the part label a stroke is most likely
// drawing, and the stroke a point (the eraser) is on.
#include <optional>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/store.h"
#include "engine/session/session_state.h"

namespace s2d::session {

// The label of the reference model's part whose projected box overlaps the stroke's box most;
// a stroke inside no part's box goes to the part whose box centre is nearest.
std::string guess_label(const database::Database& db, const SessionState& state, const std::vector<glm::vec2>& stroke);

// The stroke whose line passes nearest `p`, if one passes within `within` pixels.
std::optional<size_t> nearest_stroke(const features::Sketch& sketch, glm::vec2 p, float within);

}  // namespace s2d::session
