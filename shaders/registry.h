#pragma once
// SPIR-V modules compiled from shaders/*.glsl at build time and embedded in the binary.
#include <cstdint>
#include <span>
#include <string_view>

namespace s2d::shaders {

struct Module {
    std::string_view name;           // file name without ".glsl", e.g. "contour_segments.comp"
    std::span<const uint32_t> words; // SPIR-V code
};

// Every embedded module, in build order.
std::span<const Module* const> all();
// The module with this name, or nullptr.
const Module* find(std::string_view name);

}  // namespace s2d::shaders
