#include "engine/evaluation/accuracy.h"

#include <algorithm>
#include <random>
#include <set>
#include <sstream>

#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/features/galf.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/image/png.h"
#include "engine/index/vocabulary.h"

namespace s2d::evaluation {
namespace {

int style_agreement(const nlohmann::json& a, const nlohmann::json& b) {
    int n = 0;
    for (auto& [k, v] : a.items())
        if (b.contains(k) && b[k] == v) ++n;
    return n;
}

}  // namespace

AccuracyResult evaluate_accuracy(const retrieval::RetrievalIndex& ix, const AccuracyParams& p) {
    const database::Database& db = ix.db();
    if (!db.meta.contains("styles")) throw std::invalid_argument("the database records no generator styles (meta.styles)");
    const nlohmann::json& styles = db.meta["styles"];
    std::mt19937_64 rng(p.seed);
    contours::ViewSphere sphere(ix.views());
    features::NormalizeParams normalize;
    normalize.size = db.views->params.normalize.size;
    contours::ContourParams cp = db.views->params.contours;
    cp.image_size = normalize.size;
    features::GalfExtractor galf(normalize.size);
    AccuracyResult result;

    std::map<int, std::vector<uint32_t>> models_by_group;
    for (uint32_t m = 0; m < db.models.size(); ++m)
        if (int(db.models[m].parts.size()) > p.min_context && styles.contains(db.models[m].name))
            models_by_group[database::class_group(db.models[m].object_class)].push_back(m);

    for (auto& [group, models] : models_by_group) {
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
            std::vector<std::pair<int, uint32_t>> ranked;
            for (uint32_t id = 0; id < ix.part_count(); ++id) {
                const retrieval::PartRef& r = ix.part(id);
                const database::Model& m = db.models[r.model];
                if (r.model == target || database::class_group(m.object_class) != group) continue;
                if (!database::labels_compatible(label, m.parts[r.part].label) || !styles.contains(m.name)) continue;
                ranked.push_back({-style_agreement(styles[t.name], styles[m.name]), id});
            }
            std::sort(ranked.begin(), ranked.end());
            std::set<uint32_t> consistent;
            for (size_t i = 0; i < ranked.size() && i < size_t(p.top); ++i) consistent.insert(ranked[i].second);
            // The simulated sketch of the queried part from a random view.
            int view = int(rng() % uint64_t(ix.views()));
            contours::LineImages li = contours::render_contours_cpu(contours::prepare_contour_mesh(t.parts[queried].mesh),
                                                                    {sphere[view]}, cp);
            features::LineImage drawing = features::normalize_image(features::LineImage(li.size, li.size, li.view(0)), normalize);
            features::LineImage sketch = features::skeletonize(features::normalize_image(simulate_sketch(drawing, p.sketch, rng()), normalize));
            std::vector<uint32_t> words = index::assign_words(db.views->vocabularies[0], galf.extract(sketch).values);
            retrieval::Query q;
            q.object_class = t.object_class;
            q.label = label;
            q.view = view;
            q.sketch = ix.histogram(index::Term::Sketch, std::vector<uint16_t>(words.begin(), words.end()));
            q.placed = placed;
            q.top = size_t(p.top) + t.parts.size();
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
        result.scenarios[group] = count;
        for (auto [l, a] : accurate) result.rate[group][l] = count ? double(a) / double(count) : 0.0;
    }
    return result;
}

std::string accuracy_markdown(const AccuracyResult& r, const AccuracyParams& p) {
    std::ostringstream out;
    out << "| class group | scenarios |";
    for (auto [l1, l2] : p.lambdas) out << " l=(" << l1 << "," << l2 << ") |";
    out << "\n|---|---|";
    for (size_t i = 0; i < p.lambdas.size(); ++i) out << "---|";
    out << "\n";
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
    // Bars: one group of len(lambdas) per class group, height = rate; grey gridlines at 0.25.
    const int bar = 10, gap = 24, height = 200;
    int groups = int(r.rate.size());
    int width = std::max(1, groups) * (int(p.lambdas.size()) * bar + gap) + gap;
    image::Image8 im(width, height + 20, 3, 255);
    for (int g = 1; g <= 4; ++g)
        for (int x = 0; x < width; ++x) std::fill_n(im.at(x, height - g * height / 4), 3, uint8_t(220));
    int x0 = gap;
    for (const auto& [group, rates] : r.rate) {
        int i = 0;
        for (auto l : p.lambdas) {
            int h = int(rates.at(l) * height);
            // Colour from the lambdas: red = lambda1, blue = lambda2.
            uint8_t rgb[3] = {uint8_t(60 + 180 * l.first), 90, uint8_t(60 + 180 * l.second)};
            for (int y = height - h; y < height; ++y)
                for (int x = x0 + i * bar; x < x0 + (i + 1) * bar - 2; ++x) std::copy(rgb, rgb + 3, im.at(x, y));
            ++i;
        }
        x0 += int(p.lambdas.size()) * bar + gap;
    }
    image::write_png(path, im);
}

}  // namespace s2d::evaluation
