#include "ui/cli/bench/plot.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "engine/image/png.h"
#include "engine/image/text.h"

namespace s2d::cli::bench {
namespace {

void fill(image::Image8& im, int x0, int y0, int x1, int y1, const uint8_t rgb[3]) {
    for (int y = std::max(0, y0); y < std::min(im.height, y1); ++y)
        for (int x = std::max(0, x0); x < std::min(im.width, x1); ++x) std::copy(rgb, rgb + 3, im.at(x, y));
}

}  // namespace

void write_ratio_plot(const std::filesystem::path& path, const BenchReport& r) {
    // x is log10 of the ratio from 1/100 to 10; bars start at 1.
    const int left = 230, right = 90, top = 56, row = 32, plot_w = 480;
    const double lo = -2.0, hi = 1.0;
    const int rows = std::max<int>(1, int(r.stages.size()));
    image::Image8 im(left + plot_w + right, top + rows * row + 44, 3, 255);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {215, 215, 215}, faster[3] = {60, 150, 80},
                  slower[3] = {200, 80, 60};
    auto x_of = [&](double ratio) {
        double l = std::clamp(std::log10(std::max(ratio, 1e-9)), lo, hi);
        return left + int((l - lo) / (hi - lo) * plot_w);
    };
    image::draw_text(im, 8, 8, "Vulkan / CPU, same run (log scale)", 2, ink);
    image::draw_text(im, 8, 30, r.device + (r.quick ? " (--quick)" : ""), 2, ink);
    const int bottom = top + rows * row;
    for (double tick : {0.01, 0.1, 1.0, 10.0}) {
        int x = x_of(tick);
        fill(im, x, top - 4, x + (tick == 1.0 ? 2 : 1), bottom, tick == 1.0 ? ink : grid);
        char label[16];
        std::snprintf(label, sizeof label, tick < 1.0 ? "%.2g" : "%.0f", tick);
        image::draw_text(im, x - image::text_width(label, 2) / 2, bottom + 6, label, 2, ink);
    }
    for (int i = 0; i < int(r.stages.size()); ++i) {
        const StageResult& s = r.stages[size_t(i)];
        const int y = top + i * row;
        // Scale 2: at scale 1 the font's 3, 5 and 8 are hard to tell apart.
        image::draw_text(im, 8, y + 9, s.name, 2, ink);
        if (s.cpu_per_s <= 0.0 || s.vulkan_per_s <= 0.0) continue;
        const double ratio = s.ratio();
        const int x1 = x_of(1.0), x2 = x_of(ratio);
        fill(im, std::min(x1, x2), y + 4, std::max(x1, x2) + 1, y + row - 4, ratio >= 1.0 ? faster : slower);
        char label[16];
        std::snprintf(label, sizeof label, ratio < 0.1 ? "%.3f" : "%.2f", ratio);
        int tx = ratio >= 1.0 ? x2 + 6 : x2 - image::text_width(label, 2) - 16;  // text_width runs a little short
        image::draw_text(im, std::max(left - 70, tx), y + 9, label, 2, ink);
    }
    image::write_png(path, im);
}

}  // namespace s2d::cli::bench
