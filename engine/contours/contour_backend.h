#pragma once
// Which implementation draws contours: the Vulkan renderer or the CPU one. Both give the
// same lines (tests/contours_render_test.cpp holds them to 95% of line pixels within 1 px).
//
// Automatic picks Vulkan on a GPU and the CPU path on a CPU Vulkan device such as lavapipe,
// where the CPU path is the faster (docs/performance.md has the figures): lavapipe runs vertex
// processing and primitive setup on one thread, and the view sphere is 169 x #F triangles.
#include <string>

#include "engine/gpu/context.h"

namespace s2d::contours {

enum class ContourBackend { Automatic, Vulkan, Cpu };

// Resolves Automatic for `context` (nullptr: no device, so Cpu).
ContourBackend resolve_backend(ContourBackend requested, const gpu::Context* context);

// "auto", "vulkan", "cpu"; throws std::invalid_argument for anything else.
ContourBackend parse_backend(const std::string& name);
const char* backend_name(ContourBackend backend);

}  // namespace s2d::contours
