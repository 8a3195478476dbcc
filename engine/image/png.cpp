#include "engine/image/png.h"

#include <algorithm>
#include <stdexcept>

#include <vector>

#include <stb_image.h>
#include <stb_image_write.h>

#include "engine/io/atomic_file.h"

namespace s2d::image {

void write_png(const std::filesystem::path& path, const Image8& image) {
    if (image.width <= 0 || image.height <= 0)
        throw std::runtime_error(path.string() + ": cannot write an empty image");
    // Encoded in memory, then written atomically: a picture is whole or not there.
    std::vector<uint8_t> bytes;
    auto append = [](void* context, void* data, int size) {
        auto* out = static_cast<std::vector<uint8_t>*>(context);
        out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
    };
    if (!stbi_write_png_to_func(append, &bytes, image.width, image.height, image.channels, image.pixels.data(),
                                image.width * image.channels))
        throw std::runtime_error(path.string() + ": cannot encode PNG");
    io::write_file_atomically(path, bytes);
}

namespace {

// stb_image grows its buffer to what a PNG chunk claims before it looks for the bytes, so a
// chunk that claims a gigabyte costs a gigabyte: every chunk must fit in the file before stb
// sees it. (Other formats stb reads have no such length fields.)
void check_png_chunks(std::span<const uint8_t> bytes, const std::string& name) {
    static const uint8_t signature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};
    if (bytes.size() < 8 || !std::equal(signature, signature + 8, bytes.begin())) return;
    size_t at = 8;
    while (at + 8 <= bytes.size()) {
        const uint64_t length =
            uint64_t(bytes[at]) << 24 | uint64_t(bytes[at + 1]) << 16 | uint64_t(bytes[at + 2]) << 8 | bytes[at + 3];
        const std::string type(reinterpret_cast<const char*>(bytes.data() + at + 4), 4);
        if (length + 12 > bytes.size() - at)
            throw std::runtime_error(name + ": damaged PNG: chunk '" + type + "' at byte " + std::to_string(at) +
                                     " claims " + std::to_string(length) + " bytes, the file has " +
                                     std::to_string(bytes.size() - at - 12) + " left");
        at += size_t(length) + 12;
        if (type == "IEND") return;
    }
}

}  // namespace

Image8 read_image(const std::filesystem::path& path, int channels) {
    const std::string name = path.string();
    const std::string file = io::read_file(path, kMostImageFileBytes);
    const std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(file.data()), file.size());
    check_png_chunks(bytes, name);
    if (bytes.size() > size_t(INT32_MAX)) throw std::runtime_error(name + ": too large to read as a picture");
    int w = 0, h = 0, c = 0;
    // The size from the header first: a picture that claims more pixels is refused before
    // anything is allocated for it.
    if (stbi_info_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c) &&
        int64_t(w) * int64_t(h) > kMostImagePixels)
        throw std::runtime_error(name + ": " + std::to_string(w) + " x " + std::to_string(h) +
                                 " pixels: too large (s2d reads pictures of at most 8192 x 8192)");
    unsigned char* data = stbi_load_from_memory(bytes.data(), int(bytes.size()), &w, &h, &c, channels);
    if (!data) throw std::runtime_error(name + ": cannot read image (" + std::string(stbi_failure_reason()) + ")");
    Image8 out(w, h, channels);
    std::copy(data, data + out.pixels.size(), out.pixels.begin());
    stbi_image_free(data);
    if (w == 0 || h == 0) throw std::runtime_error(name + ": image has zero size");
    return out;
}

Image8 mask_to_drawing(std::span<const uint8_t> mask, int size) {
    Image8 out(size, size, 1);
    for (size_t i = 0; i < out.pixels.size(); ++i) out.pixels[i] = uint8_t(255 - mask[i]);
    return out;
}

Image8 contact_sheet(const std::vector<std::span<const uint8_t>>& masks, int size, int tile, int columns) {
    int count = int(masks.size());
    int rows = (count + columns - 1) / columns;
    Image8 sheet(columns * tile, std::max(rows, 1) * tile, 1, 255);
    for (int i = 0; i < count; ++i) {
        int ox = (i % columns) * tile, oy = (i / columns) * tile;
        // Box-filter downscale: a tile pixel is as dark as the share of line pixels under it,
        // boosted so thin lines stay visible.
        for (int ty = 0; ty < tile; ++ty)
            for (int tx = 0; tx < tile; ++tx) {
                int x0 = tx * size / tile, x1 = std::max(x0 + 1, (tx + 1) * size / tile);
                int y0 = ty * size / tile, y1 = std::max(y0 + 1, (ty + 1) * size / tile);
                int sum = 0, n = 0;
                for (int y = y0; y < y1; ++y)
                    for (int x = x0; x < x1; ++x, ++n) sum += masks[size_t(i)][size_t(y) * size + x];
                float coverage = std::min(1.0f, 2.5f * float(sum) / (255.0f * float(n)));
                *sheet.at(ox + tx, oy + ty) = uint8_t(255.0f * (1.0f - coverage));
            }
        for (int k = 0; k < tile; ++k) {
            *sheet.at(ox + k, oy) = 200;
            *sheet.at(ox, oy + k) = 200;
        }
    }
    return sheet;
}

Image8 tile_row_major(const std::vector<Image8>& pictures, int columns, int gap) {
    if (pictures.empty()) return {};
    const int w = pictures[0].width, h = pictures[0].height;
    int channels = 1;
    for (const Image8& p : pictures) {
        if (p.width != w || p.height != h) throw std::invalid_argument("tile_row_major: pictures differ in size");
        channels = std::max(channels, p.channels == 4 ? 3 : p.channels);
    }
    const int rows = (int(pictures.size()) + columns - 1) / columns;
    Image8 out(columns * w + (columns - 1) * gap, rows * h + (rows - 1) * gap, channels, 255);
    for (size_t i = 0; i < pictures.size(); ++i) {
        int ox = int(i % size_t(columns)) * (w + gap), oy = int(i / size_t(columns)) * (h + gap);
        const Image8& p = pictures[i];
        for (int y = 0; y < h; ++y)
            for (int x = 0; x < w; ++x)
                for (int c = 0; c < channels; ++c) out.at(ox + x, oy + y)[c] = p.at(x, y)[p.channels == 1 ? 0 : c];
    }
    return out;
}

}  // namespace s2d::image
