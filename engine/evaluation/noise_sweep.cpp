#include "engine/evaluation/noise_sweep.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

#include "engine/image/draw.h"
#include "engine/image/png.h"
#include "engine/image/text.h"

namespace s2d::evaluation {
namespace {

double mean_excess(const std::vector<DesignRun>& runs) {
    double sum = 0.0;
    for (const DesignRun& d : runs) sum += d.excess();
    return runs.empty() ? 0.0 : sum / double(runs.size());
}

}  // namespace

NoiseSweep sweep_noise(const retrieval::RetrievalIndex& ix, const RebuildParams& params,
                       const std::vector<float>& levels) {
    NoiseSweep sweep;
    sweep.levels = levels;
    for (float level : levels) {
        RebuildParams at = params;
        at.sketch.level = level;
        sweep.results.push_back(evaluate_rebuilds(ix, at));
    }
    return sweep;
}

std::string noise_sweep_markdown(const NoiseSweep& sweep, const RebuildParams& p) {
    std::ostringstream out;
    out << "| class | noise | designs x sketches | excess clicks, lambda (" << p.lambdas.front().first << ", "
        << p.lambdas.front().second << ") | excess clicks, lambda (" << p.lambdas.back().first << ", "
        << p.lambdas.back().second << ") | difference (95% CI) |\n"
        << "|---|---|---|---|---|---|\n";
    if (sweep.results.empty()) return out.str();
    for (const auto& [c, unused] : sweep.results.front().runs)
        for (size_t i = 0; i < sweep.levels.size(); ++i) {
            const auto& by_lambda = sweep.results[i].runs.at(c);
            const std::vector<DesignRun>& a = by_lambda.at(p.lambdas.front());
            const std::vector<DesignRun>& b = by_lambda.at(p.lambdas.back());
            PairedDifference d = lambda_difference(by_lambda, p, p.lambdas.size() - 1);
            char buf[200];
            std::snprintf(buf, sizeof buf, "| %s | %.2f | %zu | %.2f | %.2f | %+.2f (%+.2f, %+.2f) |\n",
                          database::class_name(c), double(sweep.levels[i]), a.size(), mean_excess(a), mean_excess(b),
                          d.mean, d.low, d.high);
            out << buf;
        }
    return out.str();
}

void write_noise_sweep_plot(const std::string& path, const NoiseSweep& sweep, const RebuildParams& p) {
    // A panel per class: x the noise level, y the mean excess clicks per design; grey without
    // context (the first lambdas), blue with (the last); a star over a level where the paired
    // difference's interval excludes zero.
    const int panel_w = 260, panel_h = 170, left = 40, top = 40, gap = 50, columns = 3;
    const size_t classes = sweep.results.empty() ? 0 : sweep.results.front().runs.size();
    const int rows = int((classes + columns - 1) / columns);
    image::Image8 im(left + columns * (panel_w + gap), top + std::max(1, rows) * (panel_h + gap + 20) + 30, 3, 255);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {215, 215, 215}, without[3] = {140, 140, 140},
                  with[3] = {40, 90, 200};
    image::draw_text(im, left, 8, "excess clicks per design against sketch noise", 2, ink);
    if (classes == 0 || sweep.levels.empty()) {
        image::write_png(path, im);
        return;
    }
    double y_max = 1.0;
    for (const RebuildResult& r : sweep.results)
        for (const auto& [c, by_lambda] : r.runs)
            for (const auto& [l, runs] : by_lambda) y_max = std::max(y_max, mean_excess(runs));
    y_max = std::ceil(y_max);
    const float x_lo = *std::min_element(sweep.levels.begin(), sweep.levels.end());
    const float x_hi = std::max(x_lo + 1e-3f, *std::max_element(sweep.levels.begin(), sweep.levels.end()));
    int k = 0;
    for (const auto& [c, unused] : sweep.results.front().runs) {
        const int px = left + (k % columns) * (panel_w + gap), py = top + (k / columns) * (panel_h + gap + 20);
        ++k;
        image::draw_text(im, px, py, database::class_name(c), 1, ink);
        const int y0 = py + 14, y1 = y0 + panel_h;
        for (int g = 0; g <= 4; ++g) {
            const int y = y1 - g * panel_h / 4;
            for (int x = px; x < px + panel_w; ++x) image::put_pixel(im, x, y, grid);
            char label[16];
            std::snprintf(label, sizeof label, "%.1f", y_max * double(g) / 4.0);
            image::draw_text(im, px - 30, y - 4, label, 1, ink);
        }
        auto to_x = [&](float level) { return px + 10 + int(float(panel_w - 20) * (level - x_lo) / (x_hi - x_lo)); };
        auto to_y = [&](double v) { return y1 - int(double(panel_h) * v / y_max); };
        for (int which = 0; which < 2; ++which) {
            const Lambdas l = which == 0 ? p.lambdas.front() : p.lambdas.back();
            const uint8_t* colour = which == 0 ? without : with;
            for (size_t i = 0; i < sweep.levels.size(); ++i) {
                const int x = to_x(sweep.levels[i]), y = to_y(mean_excess(sweep.results[i].runs.at(c).at(l)));
                image::draw_marker(im, x, y, 2, colour);
                if (i > 0) {
                    const int xp = to_x(sweep.levels[i - 1]),
                              yp = to_y(mean_excess(sweep.results[i - 1].runs.at(c).at(l)));
                    image::draw_line(im, xp, yp, x, y, colour);
                }
            }
        }
        for (size_t i = 0; i < sweep.levels.size(); ++i) {
            const auto& by_lambda = sweep.results[i].runs.at(c);
            PairedDifference d = lambda_difference(by_lambda, p, p.lambdas.size() - 1);
            char label[16];
            std::snprintf(label, sizeof label, "%.1f", double(sweep.levels[i]));
            image::draw_text(im, to_x(sweep.levels[i]) - 8, y1 + 6, label, 1, ink);
            if (d.high < 0.0 || d.low > 0.0)
                image::draw_text(im, to_x(sweep.levels[i]) - 3, y0 + 2, "*", 2, d.high < 0.0 ? with : ink);
        }
    }
    const int ly = im.height - 22;
    for (int which = 0; which < 2; ++which) {
        const Lambdas l = which == 0 ? p.lambdas.front() : p.lambdas.back();
        const uint8_t* colour = which == 0 ? without : with;
        const int lx = left + which * 240;
        for (int y = ly; y < ly + 10; ++y)
            for (int x = lx; x < lx + 10; ++x) image::put_pixel(im, x, y, colour);
        char label[64];
        std::snprintf(label, sizeof label, "lambda (%.1f, %.1f)", l.first, l.second);
        image::draw_text(im, lx + 16, ly, label, 1, ink);
    }
    image::draw_text(im, left + 480, ly, "* interval of the difference excludes 0", 1, ink);
    image::write_png(path, im);
}

}  // namespace s2d::evaluation
