#pragma once
// PNG files (stb_image_write / stb_image) and the pictures s2d makes of line images.
#include <cstdint>
#include <filesystem>
#include <span>
#include <vector>

namespace s2d::image {

// An 8-bit image with 1 (grey), 3 (RGB) or 4 (RGBA) channels, rows top to bottom.
struct Image8 {
    int width = 0;
    int height = 0;
    int channels = 1;
    std::vector<uint8_t> pixels;

    Image8() = default;
    Image8(int w, int h, int c, uint8_t fill = 0) : width(w), height(h), channels(c), pixels(size_t(w) * h * c, fill) {}
    uint8_t* at(int x, int y) { return pixels.data() + (size_t(y) * width + x) * channels; }
    const uint8_t* at(int x, int y) const { return pixels.data() + (size_t(y) * width + x) * channels; }
};

// Writes a PNG; throws std::runtime_error naming the path when it cannot.
void write_png(const std::filesystem::path& path, const Image8& image);
// Reads a PNG (or any format stb_image reads) as `channels` channels; throws naming the path.
// The most pixels read_image accepts (8192 x 8192).
constexpr int64_t kMostImagePixels = int64_t(8192) * 8192;
// The largest picture file read_image reads (an 8192 x 8192 RGBA PNG stored raw is 256 MiB).
constexpr std::uintmax_t kMostImageFileBytes = std::uintmax_t(272) << 20;
Image8 read_image(const std::filesystem::path& path, int channels);

// A line mask (255 = line) as a drawing: dark lines on white paper.
Image8 mask_to_drawing(std::span<const uint8_t> mask, int size);

// A grid of drawings of every mask, each scaled to `tile` pixels, `columns` per row, with a
// thin frame around each tile.
Image8 contact_sheet(const std::vector<std::span<const uint8_t>>& masks, int size, int tile, int columns);

// Pictures of equal size side by side, `columns` to a row, `gap` white pixels between them;
// grey pictures are turned into RGB when any picture is RGB.
Image8 tile_row_major(const std::vector<Image8>& pictures, int columns, int gap);

}  // namespace s2d::image
