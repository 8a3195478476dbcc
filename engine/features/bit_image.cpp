#include "engine/features/bit_image.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cstring>
#ifdef __SSE2__
#include <emmintrin.h>
#endif

namespace s2d::features {
namespace {

static_assert(std::endian::native == std::endian::little,
              "unpack_bits writes pixels as the bytes of a little-endian word");

// The 8 pixels (0 or 255) of each byte of a packed row, low bit first.
const std::array<uint64_t, 256>& byte_pixels() {
    static const std::array<uint64_t, 256> table = [] {
        std::array<uint64_t, 256> t{};
        for (unsigned b = 0; b < 256; ++b)
            for (unsigned i = 0; i < 8; ++i)
                if (b >> i & 1u) t[b] |= uint64_t(0xff) << (8 * i);
        return t;
    }();
    return table;
}

}  // namespace

// 16 pixels a compare-and-movemask.
void pack_bits(const LineImage& image, uint32_t* words) {
    const uint32_t per_row = words_per_row(image.width);
    std::fill_n(words, size_t(per_row) * image.height, 0u);
    for (int y = 0; y < image.height; ++y) {
        const uint8_t* row = image.pixels.data() + size_t(y) * image.width;
        uint32_t* out = words + size_t(y) * per_row;
        int x = 0;
#ifdef __SSE2__
        const __m128i zero = _mm_setzero_si128();
        for (; x + 16 <= image.width; x += 16) {
            __m128i v = _mm_loadu_si128(reinterpret_cast<const __m128i*>(row + x));
            uint32_t bits = ~uint32_t(_mm_movemask_epi8(_mm_cmpeq_epi8(v, zero))) & 0xffffu;
            out[x >> 5] |= bits << (x & 31);  // x is a multiple of 16: never straddles a word
        }
#endif
        for (; x < image.width; ++x)
            if (row[x]) out[x >> 5] |= 1u << (x & 31);
    }
}

// 8 pixels a table lookup.
LineImage unpack_bits(const uint32_t* words, int width, int height) {
    const uint32_t per_row = words_per_row(width);
    const auto& table = byte_pixels();
    LineImage image(width, height);
    for (int y = 0; y < height; ++y) {
        const uint32_t* in = words + size_t(y) * per_row;
        uint8_t* row = image.pixels.data() + size_t(y) * width;
        int x = 0;
        for (; x + 8 <= width; x += 8) {  // pixels are little-endian bytes of the table entry
            uint64_t pixels = table[(in[x >> 5] >> (x & 31)) & 0xffu];
            std::memcpy(row + x, &pixels, 8);
        }
        for (; x < width; ++x) row[x] = (in[x >> 5] >> (x & 31)) & 1u ? 255 : 0;
    }
    return image;
}

}  // namespace s2d::features
