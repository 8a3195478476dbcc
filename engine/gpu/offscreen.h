#pragma once
// Drawing into an offscreen colour image with a depth buffer (dynamic rendering): both are
// cleared, their previous contents discarded. The contour renderer and the shaded renderer
// both start their passes this way. With a `resolve` image the colour image is multisampled and
// is averaged into `resolve` when the pass ends (only `resolve` keeps the picture).
#include <vulkan/vulkan.h>

#include "engine/gpu/image.h"

namespace s2d::gpu {

struct OffscreenTarget {
    const Image* color = nullptr;
    const Image* depth = nullptr;
    const Image* resolve = nullptr;  // single-sampled, colour format; nullptr: `color` keeps the picture
    VkClearColorValue clear{};       // the colour image's clear value
    uint32_t width = 0, height = 0, layers = 1;
};

// Moves the images to their attachment layouts (from whatever they held) and begins
// rendering to them over the whole target; the caller ends it with vkCmdEndRendering.
void begin_offscreen_rendering(VkCommandBuffer commands, const OffscreenTarget& target);

}  // namespace s2d::gpu
