#include "tests/support/image_compare.h"

#include <algorithm>

namespace s2d::testing {
namespace {

// Share of `from`'s line pixels with a line pixel of `to` within `radius`.
double share_near(std::span<const uint8_t> from, std::span<const uint8_t> to, int size, int radius, size_t& count) {
    size_t near = 0;
    count = 0;
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            if (!from[size_t(y) * size + x]) continue;
            ++count;
            bool found = false;
            for (int dy = -radius; dy <= radius && !found; ++dy)
                for (int dx = -radius; dx <= radius && !found; ++dx) {
                    int xx = x + dx, yy = y + dy;
                    if (xx >= 0 && yy >= 0 && xx < size && yy < size && to[size_t(yy) * size + xx]) found = true;
                }
            near += found;
        }
    return count ? double(near) / double(count) : 1.0;
}

}  // namespace

LineAgreement line_agreement(std::span<const uint8_t> a, std::span<const uint8_t> b, int size, int radius) {
    LineAgreement r;
    r.a_near_b = share_near(a, b, size, radius, r.a_pixels);
    r.b_near_a = share_near(b, a, size, radius, r.b_pixels);
    return r;
}

}  // namespace s2d::testing
