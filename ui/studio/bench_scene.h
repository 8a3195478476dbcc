#pragma once
// The frame-rate measurement's scene (--bench-strokes): a design of six parts of the current
// class and a canvas of N strokes, made as session steps.
#include "engine/session/session.h"

namespace s2d::studio {

void add_bench_scene(session::Session& session, int strokes);

}  // namespace s2d::studio
