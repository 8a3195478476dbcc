#include "engine/image/text.h"

#include <algorithm>
#include <vector>

#include <stb_easy_font.h>

namespace s2d::image {

void draw_text(Image8& image, int x, int y, const std::string& text, int scale, const uint8_t rgb[3]) {
    // stb_easy_font writes 64 bytes a quad, up to ~10 quads a glyph (an 8 is 7): 300 bytes a
    // character cut the last glyph of digit-heavy labels ("0.058" drew as "0.05?").
    std::vector<char> buffer(text.size() * 1024 + 64);
    std::string copy = text;
    unsigned char colour[4] = {0, 0, 0, 255};
    int quads = stb_easy_font_print(0.0f, 0.0f, copy.data(), colour, buffer.data(), int(buffer.size()));
    // Each quad: 4 vertices of (x, y, z, colour), 16 bytes each, axis-aligned.
    const float* v = reinterpret_cast<const float*>(buffer.data());
    for (int q = 0; q < quads; ++q) {
        const float* a = v + q * 16;
        int x0 = int(a[0]), y0 = int(a[1]), x1 = int(a[8]), y1 = int(a[9]);
        for (int yy = y0 * scale; yy < y1 * scale; ++yy)
            for (int xx = x0 * scale; xx < x1 * scale; ++xx) {
                int px = x + xx, py = y + yy;
                if (px < 0 || py < 0 || px >= image.width || py >= image.height) continue;
                uint8_t* p = image.at(px, py);
                for (int c = 0; c < std::min(image.channels, 3); ++c) p[c] = image.channels == 1 ? rgb[0] : rgb[c];
            }
    }
}

int text_width(const std::string& text, int scale) {
    std::string copy = text;
    return stb_easy_font_width(copy.data()) * scale;
}

}  // namespace s2d::image
