#include "engine/features/skeleton.h"

#include <array>

namespace s2d::features {
namespace {

// Whether sub-iteration `pass` removes a line pixel whose neighbours P2..P9 (clockwise from
// north) are the bits 0..7 of `code`: 2 <= B <= 6 neighbours set, exactly one 0 -> 1
// transition around the ring (A = 1), and the pass's two products of neighbours zero.
bool removes(int pass, unsigned code) {
    int p[8];
    for (int i = 0; i < 8; ++i) p[i] = (code >> i) & 1u;
    int b = 0, a = 0;
    for (int i = 0; i < 8; ++i) {
        b += p[i];
        a += (p[i] == 0 && p[(i + 1) % 8] == 1);
    }
    bool c1 = pass == 0 ? (p[0] * p[2] * p[4]) == 0 : (p[0] * p[2] * p[6]) == 0;
    bool c2 = pass == 0 ? (p[2] * p[4] * p[6]) == 0 : (p[0] * p[4] * p[6]) == 0;
    return b >= 2 && b <= 6 && a == 1 && c1 && c2;
}

// The decision for all 256 neighbourhoods of each pass, computed once.
const std::array<std::array<uint8_t, 256>, 2>& removal_table() {
    static const auto table = [] {
        std::array<std::array<uint8_t, 256>, 2> t{};
        for (int pass = 0; pass < 2; ++pass)
            for (unsigned code = 0; code < 256; ++code) t[size_t(pass)][code] = removes(pass, code);
        return t;
    }();
    return table;
}

// One sub-iteration on images padded with a one-pixel background border (stride w + 2);
// returns whether any pixel was removed.
bool zhang_suen_pass(const std::vector<uint8_t>& src, std::vector<uint8_t>& dst, int w, int h, int pass) {
    const auto& table = removal_table()[size_t(pass)];
    const int stride = w + 2;
    bool changed = false;
    for (int y = 1; y <= h; ++y) {
        const uint8_t* up = src.data() + size_t(y - 1) * stride;
        const uint8_t* row = src.data() + size_t(y) * stride;
        const uint8_t* down = src.data() + size_t(y + 1) * stride;
        uint8_t* out = dst.data() + size_t(y) * stride;
        for (int x = 1; x <= w; ++x) {
            if (!row[x]) {
                out[x] = 0;
                continue;
            }
            unsigned code = unsigned(up[x]) | unsigned(up[x + 1]) << 1 | unsigned(row[x + 1]) << 2 | unsigned(down[x + 1]) << 3 |
                            unsigned(down[x]) << 4 | unsigned(down[x - 1]) << 5 | unsigned(row[x - 1]) << 6 |
                            unsigned(up[x - 1]) << 7;
            uint8_t remove = table[code];
            out[x] = uint8_t(1 - remove);
            changed |= remove != 0;
        }
    }
    return changed;
}

}  // namespace

LineImage skeletonize(const LineImage& image, SkeletonReport* report) {
    const int w = image.width, h = image.height, stride = w + 2;
    std::vector<uint8_t> a(size_t(stride) * (h + 2), 0), b(a.size(), 0);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) a[size_t(y + 1) * stride + size_t(x + 1)] = image.at(x, y) ? 1 : 0;
    int iterations = 0;
    for (;;) {
        ++iterations;
        bool changed = zhang_suen_pass(a, b, w, h, 0);
        changed |= zhang_suen_pass(b, a, w, h, 1);
        if (!changed) break;
    }
    if (report) report->iterations = iterations;
    LineImage out(w, h);
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) out.at(x, y) = a[size_t(y + 1) * stride + size_t(x + 1)] ? 255 : 0;
    return out;
}

}  // namespace s2d::features
