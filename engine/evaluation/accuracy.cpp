#include "engine/evaluation/accuracy.h"

#include "engine/session/session_state.h"

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/evaluation/part_similarity.h"
#include "engine/features/normalize.h"
#include "engine/image/png.h"
#include "engine/image/text.h"
#include "engine/retrieval/sketch_encoder.h"

namespace s2d::evaluation {

AccuracyResult evaluate_accuracy(const retrieval::RetrievalIndex& ix, const AccuracyParams& p) {
    const database::Database& db = ix.db();
    // The generator's styles when the database has them; geometry alone otherwise.
    const bool by_style = db.meta.has_styles();
    std::mt19937_64 rng(p.seed);
    contours::ViewSphere sphere(ix.views());
    retrieval::SketchEncoder encoder(ix);
    AccuracyResult result;

    std::map<int, std::vector<uint32_t>> models_by_group;
    for (uint32_t m = 0; m < db.models.size(); ++m)
        if (int(db.models[m].parts.size()) > p.min_context && (!by_style || db.meta.style(db.models[m].name)))
            models_by_group[database::class_group(db.models[m].object_class)].push_back(m);

    for (auto& [group, models] : models_by_group) {
        // A database still building has words for some groups only (has_words): the others
        // draw their scenarios all the same, so that the groups measured get the scenarios
        // they get on the finished file, and are left out of the result.
        const bool described = ix.described(ix.id_of({models.front(), 0}));
        std::map<std::pair<double, double>, int> accurate;
        int count = 0;
        for (int s = 0; s < p.scenarios_per_group; ++s) {
            uint32_t target = models[rng() % models.size()];
            const database::Model& t = db.models[target];
            uint32_t queried = uint32_t(rng() % t.parts.size());
            const std::string& label = t.parts[queried].label;
            std::vector<retrieval::PartRef> placed;
            for (uint32_t k = 0; k < t.parts.size(); ++k)
                if (t.parts[k].label != label) placed.push_back({target, k});
            if (int(placed.size()) < p.min_context) continue;
            // The consistent list: parts of the label in other models, by style agreement.
            std::vector<std::pair<float, uint32_t>> ranked;
            std::vector<std::string> placed_labels;
            for (const retrieval::PartRef& pr : placed) placed_labels.push_back(t.parts[pr.part].label);
            for (uint32_t id = 0; id < ix.part_count(); ++id) {
                const retrieval::PartRef& r = ix.part(id);
                const database::Model& m = db.models[r.model];
                if (r.model == target || database::class_group(m.object_class) != group) continue;
                if (!database::labels_compatible(label, m.parts[r.part].label)) continue;
                if (by_style) {
                    if (!db.meta.style(m.name)) continue;
                    ranked.push_back({-float(style_agreement(*db.meta.style(t.name), *db.meta.style(m.name))), id});
                } else {
                    ranked.push_back({model_shape_distance(t, m, placed_labels), id});
                }
            }
            std::sort(ranked.begin(), ranked.end());
            std::set<uint32_t> consistent;
            for (size_t i = 0; i < ranked.size() && i < size_t(p.top); ++i) consistent.insert(ranked[i].second);
            // The simulated sketch of the queried part from a random view.
            int view = int(rng() % uint64_t(ix.views()));
            assembly::CanvasView canvas;
            canvas.frame = sphere[view];
            canvas.size = session::kCanvasSize;
            features::Sketch sketch = human_sketch(t.parts[queried].mesh, canvas, p.sketch, rng());
            if (sketch.strokes.empty() || !described) continue;  // the part shows no line from this view
            retrieval::QuerySettings settings;
            settings.nearby_views = p.nearby_views;
            settings.scoring = p.scoring;
            settings.top = size_t(p.top) + t.parts.size();  // room for the held-out model's own parts
            retrieval::Query q = retrieval::canvas_query(ix, t.object_class, label, encoder.encode(sketch),
                                                         canvas.frame.toward_camera, placed, settings);
            ++count;
            for (auto [l1, l2] : p.lambdas) {
                q.lambda1 = l1;
                q.lambda2 = l2;
                int hits = 0, shown = 0;
                for (const retrieval::Candidate& c : retrieval::retrieve(ix, q)) {
                    if (c.part.model == target) continue;  // held out
                    if (shown++ >= p.top) break;
                    hits += consistent.count(ix.id_of(c.part)) != 0;
                }
                accurate[{l1, l2}] += hits >= p.needed;
            }
        }
        if (!described) continue;
        result.scenarios[group] = count;
        for (auto [l, a] : accurate) result.rate[group][l] = count ? double(a) / double(count) : 0.0;
    }
    return result;
}

std::string accuracy_table_header(const AccuracyParams& p) {
    std::ostringstream out;
    out << "| class group | scenarios |";
    for (auto [l1, l2] : p.lambdas) out << " l=(" << l1 << "," << l2 << ") |";
    out << "\n|---|---|";
    for (size_t i = 0; i < p.lambdas.size(); ++i) out << "---|";
    out << "\n";
    return out.str();
}

std::string accuracy_markdown(const AccuracyResult& r, const AccuracyParams& p) {
    std::ostringstream out;
    out << accuracy_table_header(p);
    for (const auto& [group, rates] : r.rate) {
        out << "| " << database::class_group_name(group) << " | " << r.scenarios.at(group) << " |";
        for (auto l : p.lambdas) {
            char buf[16];
            std::snprintf(buf, sizeof buf, "%.2f", rates.at(l));
            out << " " << buf << " |";
        }
        out << "\n";
    }
    return out.str();
}

void write_accuracy_plot(const std::string& path, const AccuracyResult& r, const AccuracyParams& p) {
    // One group of bars per class group, one bar per (lambda1, lambda2); y from 0 to 1 with
    // gridlines every 0.25; a legend of the lambdas below.
    const int bar = 14, gap = 30, plot_h = 220, left = 44, top = 30, bottom = 40;
    const int groups = std::max(1, int(r.rate.size()));
    const int group_w = int(p.lambdas.size()) * bar;
    const int width = left + groups * (group_w + gap) + gap;
    const int legend_h = 16 * int((p.lambdas.size() + 2) / 3) + 8;
    image::Image8 im(width, top + plot_h + bottom + legend_h, 3, 255);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {215, 215, 215};
    auto colour = [](std::pair<double, double> l, uint8_t rgb[3]) {  // red grows with lambda1, blue with lambda2
        rgb[0] = uint8_t(60 + 180 * l.first);
        rgb[1] = 90;
        rgb[2] = uint8_t(60 + 180 * l.second);
    };
    image::draw_text(im, left, 8, "retrieval accuracy (3+ of top 10 consistent)", 2, ink);
    for (int g = 0; g <= 4; ++g) {
        int y = top + plot_h - g * plot_h / 4;
        for (int x = left; x < width - 4; ++x) std::copy(grid, grid + 3, im.at(x, y));
        char label[8];
        std::snprintf(label, sizeof label, "%.2f", double(g) / 4.0);
        image::draw_text(im, 4, y - 6, label, 2, ink);
    }
    int x0 = left + gap;
    for (const auto& [group, rates] : r.rate) {
        int i = 0;
        for (auto l : p.lambdas) {
            int h = int(rates.at(l) * plot_h);
            uint8_t rgb[3];
            colour(l, rgb);
            for (int y = top + plot_h - h; y < top + plot_h; ++y)
                for (int x = x0 + i * bar; x < x0 + (i + 1) * bar - 3; ++x) std::copy(rgb, rgb + 3, im.at(x, y));
            ++i;
        }
        std::string name = database::class_group_name(group);
        image::draw_text(im, x0 + group_w / 2 - image::text_width(name, 1) / 2, top + plot_h + 8, name, 1, ink);
        image::draw_text(im, x0, top + plot_h + 22, std::to_string(r.scenarios.at(group)) + " scenarios", 1, ink);
        x0 += group_w + gap;
    }
    // Legend: the bars' order and colours.
    int ly = top + plot_h + bottom;
    for (size_t i = 0; i < p.lambdas.size(); ++i) {
        int lx = left + int(i % 3) * 140, y = ly + int(i / 3) * 16;
        uint8_t rgb[3];
        colour(p.lambdas[i], rgb);
        for (int yy = y; yy < y + 10; ++yy)
            for (int xx = lx; xx < lx + 10; ++xx) std::copy(rgb, rgb + 3, im.at(xx, yy));
        char label[48];
        std::snprintf(label, sizeof label, "%zu: l1=%.1f l2=%.1f", i + 1, p.lambdas[i].first, p.lambdas[i].second);
        image::draw_text(im, lx + 14, y, label, 1, ink);
    }
    image::write_png(path, im);
}

}  // namespace s2d::evaluation
