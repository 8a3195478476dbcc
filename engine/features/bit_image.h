#pragma once
// Line images bit-packed for the GPU kernels: row y is words_per_row(width) uints, pixel x in
// bit x % 32 of word x / 32 (shaders/shared/skeleton_push.h). Written to keep up with the
// kernels on either side of them.
#include <cstdint>

#include "engine/features/line_image.h"

namespace s2d::features {

inline uint32_t words_per_row(int width) { return uint32_t(width + 31) / 32; }

// Writes words_per_row(width) * height words.
void pack_bits(const LineImage& image, uint32_t* words);
LineImage unpack_bits(const uint32_t* words, int width, int height);

}  // namespace s2d::features
