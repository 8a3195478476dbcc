#pragma once
// The C++ side of shaders/shared/*.h, with every size pinned so a change on one side that the
// other does not see fails to compile.
#include "shaders/shared/layout.h"
#include "shaders/shared/contour_push.h"

namespace s2d::gpu_layout {
static_assert(sizeof(ContourVertex) == 64);
static_assert(sizeof(ContourView) == 48);
static_assert(sizeof(ContourPerView) == 16);
static_assert(sizeof(ContourSegment) == 32);
static_assert(sizeof(ContourCounters) == 32);
static_assert(sizeof(ContourPush) == 128);
static_assert(offsetof(ContourPush, center_radius) == 64);
static_assert(offsetof(ContourPush, sc_threshold) == 96);
}  // namespace s2d::gpu_layout
