#include "engine/features/skeleton.h"

namespace s2d::features {
namespace {

// One sub-iteration; returns whether any pixel was removed.
bool zhang_suen_pass(const LineImage& src, LineImage& dst, int pass) {
    const int w = src.width, h = src.height;
    auto px = [&](int x, int y) -> int { return (x >= 0 && y >= 0 && x < w && y < h && src.at(x, y)) ? 1 : 0; };
    bool changed = false;
    for (int y = 0; y < h; ++y)
        for (int x = 0; x < w; ++x) {
            uint8_t keep = src.at(x, y);
            if (keep) {
                // Neighbours clockwise from north: P2 .. P9.
                int p[8] = {px(x, y - 1), px(x + 1, y - 1), px(x + 1, y), px(x + 1, y + 1),
                            px(x, y + 1), px(x - 1, y + 1), px(x - 1, y), px(x - 1, y - 1)};
                int b = 0, a = 0;
                for (int i = 0; i < 8; ++i) {
                    b += p[i];
                    a += (p[i] == 0 && p[(i + 1) % 8] == 1);
                }
                bool c1 = pass == 0 ? (p[0] * p[2] * p[4]) == 0 : (p[0] * p[2] * p[6]) == 0;
                bool c2 = pass == 0 ? (p[2] * p[4] * p[6]) == 0 : (p[0] * p[4] * p[6]) == 0;
                if (b >= 2 && b <= 6 && a == 1 && c1 && c2) {
                    keep = 0;
                    changed = true;
                }
            }
            dst.at(x, y) = keep;
        }
    return changed;
}

}  // namespace

LineImage skeletonize(const LineImage& image, SkeletonReport* report) {
    LineImage a = image, b(image.width, image.height);
    int iterations = 0;
    for (;;) {
        ++iterations;
        bool changed = zhang_suen_pass(a, b, 0);
        changed |= zhang_suen_pass(b, a, 1);
        if (!changed) break;
    }
    if (report) report->iterations = iterations;
    return a;
}

}  // namespace s2d::features
