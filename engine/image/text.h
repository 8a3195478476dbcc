#pragma once
// Small labels on pictures (plots, galleries), drawn with stb_easy_font's bitmap font.
#include <string>

#include "engine/image/png.h"

namespace s2d::image {

// Draws `text` with its top-left corner at (x, y), each font pixel `scale` image pixels wide.
void draw_text(Image8& image, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]);

// Width in image pixels of `text` at `scale`.
int text_width(const std::string& text, int scale);

}  // namespace s2d::image
