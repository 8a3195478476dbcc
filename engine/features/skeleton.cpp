#include "engine/features/skeleton.h"

#include <algorithm>
#include <array>
#include <cstdint>
#include <vector>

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

}  // namespace

LineImage skeletonize(const LineImage& image, SkeletonReport* report) {
    // Only line pixels can be removed, and a drawing's lines cover a few percent of it, so each
    // sub-iteration visits the list of line pixels still set rather than the whole image. Its
    // decisions are all taken from the state before it (the removals are applied after the
    // scan), which is the algorithm's parallel update: the same result as scanning every pixel
    // into a second image.
    const int w = image.width, h = image.height, stride = w + 2;
    std::vector<uint8_t> on(size_t(stride) * size_t(h + 2), 0);  // padded with a background border
    std::vector<uint32_t> line, removed;
    for (int y = 0; y < h; ++y) {
        const uint8_t* row = image.pixels.data() + size_t(y) * size_t(w);
        for (int x = 0; x < w; ++x)
            if (row[x]) {
                const uint32_t at = uint32_t((y + 1) * stride + x + 1);
                on[at] = 1;
                line.push_back(at);
            }
    }
    const auto& tables = removal_table();
    const uint8_t* p = on.data();
    int iterations = 0;
    for (;;) {
        ++iterations;
        bool changed = false;
        for (int pass = 0; pass < 2; ++pass) {
            const auto& table = tables[size_t(pass)];
            removed.clear();
            for (uint32_t at : line) {
                const unsigned code = unsigned(p[at - stride]) | unsigned(p[at - stride + 1]) << 1 |
                                      unsigned(p[at + 1]) << 2 | unsigned(p[at + stride + 1]) << 3 |
                                      unsigned(p[at + stride]) << 4 | unsigned(p[at + stride - 1]) << 5 |
                                      unsigned(p[at - 1]) << 6 | unsigned(p[at - stride - 1]) << 7;
                if (table[code]) removed.push_back(at);
            }
            if (removed.empty()) continue;
            changed = true;
            for (uint32_t at : removed) on[at] = 0;
            line.erase(std::remove_if(line.begin(), line.end(), [&](uint32_t at) { return on[at] == 0; }), line.end());
        }
        if (!changed) break;
    }
    if (report) report->iterations = iterations;
    LineImage out(w, h);
    for (uint32_t at : line) out.at(int(at % uint32_t(stride)) - 1, int(at / uint32_t(stride)) - 1) = 255;
    return out;
}

}  // namespace s2d::features
