#include "engine/evaluation/part_recall.h"

#include <algorithm>
#include <array>
#include <bit>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <sstream>

#include "engine/contours/view_sphere.h"
#include "engine/evaluation/part_similarity.h"
#include "engine/evaluation/rebuild.h"
#include "engine/image/draw.h"
#include "engine/image/png.h"
#include "engine/image/text.h"
#include "engine/retrieval/sketch_encoder.h"
#include "engine/session/session_state.h"

namespace s2d::evaluation {
namespace {

// The model of the same class most alike `target` (see part_recall.h), or -1 when the class
// has no other model with words.
int most_alike_model(const retrieval::RetrievalIndex& ix, uint32_t target) {
    const database::Database& db = ix.db();
    const database::Model& t = db.models[target];
    std::vector<std::string> labels;
    for (const database::Part& p : t.parts)
        if (std::find(labels.begin(), labels.end(), p.label) == labels.end()) labels.push_back(p.label);
    const nlohmann::json* style = db.meta.style(t.name);
    int best = -1, best_agreement = -1;
    float best_distance = 0.0f;
    for (uint32_t m = 0; m < db.models.size(); ++m) {
        const database::Model& other = db.models[m];
        if (m == target || other.object_class != t.object_class || other.parts.empty() ||
            !ix.described(ix.id_of({m, 0})))
            continue;
        const nlohmann::json* other_style = db.meta.style(other.name);
        const int agreement = style && other_style ? style_agreement(*style, *other_style) : 0;
        const float distance = model_shape_distance(t, other, labels);
        if (agreement > best_agreement || (agreement == best_agreement && distance < best_distance))
            best = int(m), best_agreement = agreement, best_distance = distance;
    }
    return best;
}

// A seed for one sketch that does not depend on the context: the queries are paired.
uint64_t sketch_seed(uint64_t seed, const RecallQuery& q, size_t level) {
    uint64_t h = seed * 0x9E3779B97F4A7C15ull;
    for (uint64_t v : {uint64_t(q.model), uint64_t(q.part), uint64_t(std::bit_cast<uint32_t>(q.canvas_direction.x)),
                       uint64_t(std::bit_cast<uint32_t>(q.canvas_direction.z)), uint64_t(level)}) {
        h ^= v + 0x9E3779B97F4A7C15ull + (h << 6) + (h >> 2);
        h *= 0xBF58476D1CE4E5B9ull;
    }
    return h;
}

// Where the queried part ranks among the candidates, the context model's parts held out. Its
// mirrored other side (a wing's other wing) is the same shape seen mirrored and counts as it.
int rank_of(const std::vector<retrieval::Candidate>& ranked, const RecallQuery& q, int counterpart,
            retrieval::PartRef* first = nullptr) {
    int rank = 0;
    for (const retrieval::Candidate& c : ranked) {
        if (c.part.model == q.context_model) continue;
        if (++rank == 1 && first) *first = c.part;
        if (c.part.model == q.model && (c.part.part == q.part || int(c.part.part) == counterpart)) return rank;
    }
    return 0;
}

// The sketch of a query at one level, as evaluate_recall() draws it.
features::Sketch query_sketch(const retrieval::RetrievalIndex& ix, const RecallQuery& q, HumanSketchParams params,
                              uint64_t seed) {
    assembly::CanvasView canvas;
    canvas.frame = contours::view_frame(q.canvas_direction);
    canvas.size = session::kCanvasSize;
    return human_sketch(ix.db().models[q.model].parts[q.part].mesh, canvas, params, seed);
}

// The parts to sketch and the views to sketch them from, with their context models: the same
// at every noise level.
std::vector<RecallQuery> draw_queries(const retrieval::RetrievalIndex& ix, const RecallParams& p,
                                      int& without_context_model) {
    const database::Database& db = ix.db();
    contours::ViewSphere sphere(ix.views());
    if (p.min_elevation_deg > p.max_elevation_deg || p.min_elevation_deg < -90.0f || p.max_elevation_deg > 90.0f)
        throw std::invalid_argument("recall: the elevation band must lie within -90..90 degrees, lowest first");
    const float y_lo = std::sin(glm::radians(p.min_elevation_deg)), y_hi = std::sin(glm::radians(p.max_elevation_deg));
    std::vector<int> band_views;
    for (int v = 0; v < sphere.size(); ++v)
        if (sphere[v].toward_camera.y >= y_lo && sphere[v].toward_camera.y <= y_hi) band_views.push_back(v);
    if (p.canvas_at_views && band_views.empty())
        throw std::invalid_argument("recall: no precomputed view lies within the elevation band");
    std::map<database::ObjectClass, std::vector<retrieval::PartRef>> by_class;
    for (uint32_t id = 0; id < ix.part_count(); ++id)
        if (ix.described(id)) by_class[db.models[ix.part(id).model].object_class].push_back(ix.part(id));
    std::mt19937_64 rng(p.seed);
    std::map<uint32_t, int> context_of;
    // The clicks experiment's acceptance, its D2 tolerance calibrated as there on real data.
    RebuildParams acceptance;
    acceptance.d2_tolerance = calibrate_acceptance(db, acceptance).d2_tolerance;
    auto stand_ins = [&](const retrieval::PartRef& part) {
        const database::Model& m = db.models[part.model];
        int n = 0;
        for (uint32_t o = 0; o < db.models.size(); ++o) {
            if (o == part.model || db.models[o].object_class != m.object_class) continue;
            for (const database::Part& other : db.models[o].parts)
                n += close_enough(other, m.parts[part.part], acceptance, db.meta.style(db.models[o].name),
                                  db.meta.style(m.name));
        }
        return n;
    };
    std::vector<RecallQuery> queries;
    for (auto& [object_class, parts] : by_class) {
        std::shuffle(parts.begin(), parts.end(), rng);
        if (p.parts_per_class > 0 && parts.size() > size_t(p.parts_per_class)) parts.resize(size_t(p.parts_per_class));
        for (const retrieval::PartRef& part : parts) {
            auto [it, added] = context_of.try_emplace(part.model, 0);
            if (added) it->second = most_alike_model(ix, part.model);
            if (it->second < 0) {
                ++without_context_model;
                continue;
            }
            const int twins = stand_ins(part);
            for (int v = 0; v < std::max(1, p.views_per_part); ++v) {
                RecallQuery q;
                q.stand_ins = twins;
                q.object_class = object_class;
                q.model = part.model;
                q.part = part.part;
                if (p.canvas_at_views) {
                    q.view = band_views[rng() % band_views.size()];
                    q.canvas_direction = sphere[q.view].toward_camera;
                } else {
                    // Uniform on the band of the sphere: height uniform, azimuth uniform.
                    const float y = y_lo + (y_hi - y_lo) * float(rng() >> 11) * 0x1.0p-53f;
                    const float azimuth = 6.2831853f * float(rng() >> 11) * 0x1.0p-53f,
                                ring = std::sqrt(std::max(0.0f, 1.0f - y * y));
                    q.canvas_direction = glm::vec3(ring * std::sin(azimuth), y, ring * std::cos(azimuth));
                    q.view = sphere.nearest(q.canvas_direction);
                }
                q.context_model = uint32_t(it->second);
                queries.push_back(q);
            }
        }
    }
    return queries;
}

}  // namespace

RecallResult evaluate_recall(const retrieval::RetrievalIndex& ix, const RecallParams& p) {
    const database::Database& db = ix.db();
    RecallResult result;
    const std::vector<RecallQuery> drawn = draw_queries(ix, p, result.without_context_model);
    contours::ViewSphere sphere(ix.views());
    retrieval::SketchEncoder encoder(ix);
    for (size_t level = 0; level < p.levels.size(); ++level) {
        HumanSketchParams sketch_params = p.sketch;
        sketch_params.level = p.levels[level];
        std::vector<RecallQuery> done(drawn.size());
        std::vector<char> drew(drawn.size(), 0);
#pragma omp parallel for schedule(dynamic, 2)
        for (long long i = 0; i < (long long)drawn.size(); ++i) {
            RecallQuery q = drawn[size_t(i)];
            const database::Model& m = db.models[q.model];
            const features::Sketch sketch = query_sketch(ix, q, sketch_params, sketch_seed(p.seed, q, level));
            if (sketch.strokes.empty()) continue;
            retrieval::QuerySettings alone;
            alone.nearby_views = p.nearby_views;
            alone.scoring = p.scoring;
            alone.top = ix.part_count();  // every candidate: the rank of the part itself, wherever it is
            alone.lambda1 = alone.lambda2 = 0.0;
            retrieval::Query query = retrieval::canvas_query(ix, m.object_class, m.parts[q.part].label,
                                                             encoder.encode(sketch), q.canvas_direction, {}, alone);
            q.rank_alone = rank_of(retrieval::retrieve(ix, query), q, m.parts[q.part].counterpart, &q.first_alone);
            const database::Model& context = db.models[q.context_model];
            for (uint32_t k = 0; k < context.parts.size(); ++k)
                if (context.parts[k].label != query.label) query.placed.push_back({q.context_model, k});
            query.lambda1 = p.lambda1;
            query.lambda2 = p.lambda2;
            q.rank_in_context = rank_of(retrieval::retrieve(ix, query), q, m.parts[q.part].counterpart);
            done[size_t(i)] = q;
            drew[size_t(i)] = 1;
        }
        RecallLevel& out = result.levels.emplace_back();
        out.level = p.levels[level];
        for (size_t i = 0; i < drawn.size(); ++i)
            if (drew[i])
                out.queries.push_back(done[i]);
            else
                ++out.no_line;
    }
    return result;
}

std::map<database::ObjectClass, std::vector<RecallSummary>> summarise_recall(const RecallResult& r,
                                                                             const RecallParams& p) {
    std::map<database::ObjectClass, std::vector<RecallSummary>> out;
    std::set<database::ObjectClass> classes;
    for (const RecallLevel& level : r.levels)
        for (const RecallQuery& q : level.queries) classes.insert(q.object_class);
    for (database::ObjectClass c : classes)
        for (size_t l = 0; l < r.levels.size(); ++l) {
            std::array<std::vector<double>, 9> v;  // at1, at10, rr alone; in context; gains
            for (const RecallQuery& q : r.levels[l].queries) {
                if (q.object_class != c) continue;
                const int ranks[2] = {q.rank_alone, q.rank_in_context};
                double at1[2], at10[2], rr[2];
                for (int k = 0; k < 2; ++k) {
                    at1[k] = ranks[k] == 1;
                    at10[k] = ranks[k] >= 1 && ranks[k] <= 10;
                    rr[k] = ranks[k] >= 1 ? 1.0 / ranks[k] : 0.0;
                }
                const double row[9] = {at1[0],          at10[0],           rr[0],        at1[1], at10[1], rr[1],
                                       at1[1] - at1[0], at10[1] - at10[0], rr[1] - rr[0]};
                for (int k = 0; k < 9; ++k) v[size_t(k)].push_back(row[k]);
            }
            RecallSummary s;
            s.queries = int(v[0].size());
            std::vector<double> twins;
            for (const RecallQuery& q : r.levels[l].queries)
                if (q.object_class == c) twins.push_back(q.stand_ins);
            s.median_stand_ins = int(percentile(twins, 0.5));
            MeanInterval* fields[9] = {&s.at1,         &s.at10,     &s.mrr,       &s.at1_context, &s.at10_context,
                                       &s.mrr_context, &s.at1_gain, &s.at10_gain, &s.mrr_gain};
            for (int k = 0; k < 9; ++k)
                *fields[k] =
                    bootstrap_mean(v[size_t(k)], p.bootstrap_resamples, p.seed + uint64_t(l) * 16 + uint64_t(k));
            out[c].push_back(s);
        }
    return out;
}

namespace {

std::string with_interval(const MeanInterval& m, bool sign = false) {
    char buf[64];
    std::snprintf(buf, sizeof buf, sign ? "%+.2f (%+.2f, %+.2f)" : "%.2f (%.2f-%.2f)", m.mean, m.low, m.high);
    return buf;
}

}  // namespace

std::string recall_markdown(const RecallResult& r, const RecallParams& p) {
    std::ostringstream out;
    out << "| class | noise | sketches | stand-ins (median) | recall@1 | recall@10 | MRR | recall@1, context | "
           "recall@10, context | MRR, context | recall@1 gain |\n"
        << "|---|---|---|---|---|---|---|---|---|---|---|\n";
    for (const auto& [c, levels] : summarise_recall(r, p))
        for (size_t l = 0; l < levels.size(); ++l) {
            const RecallSummary& s = levels[l];
            char noise[16];
            std::snprintf(noise, sizeof noise, "%.1f", double(r.levels[l].level));
            out << "| " << database::class_name(c) << " | " << noise << " | " << s.queries << " | "
                << s.median_stand_ins << " | " << with_interval(s.at1) << " | " << with_interval(s.at10) << " | "
                << with_interval(s.mrr) << " | " << with_interval(s.at1_context) << " | "
                << with_interval(s.at10_context) << " | " << with_interval(s.mrr_context) << " | "
                << with_interval(s.at1_gain, true) << (s.at1_gain.excludes_zero() ? " *" : "") << " |\n";
        }
    return out.str();
}

void write_recall_plot(const std::string& path, const RecallResult& r, const RecallParams& p) {
    // Two panels, the sketch alone and with context; in each, x the noise level and y recall@10
    // from 0 to 1, a line per class with its 95% interval as a bar at each level.
    const int left = 50, top = 36, plot_w = 330, plot_h = 240, gap = 60, legend_w = 120;
    image::Image8 im(left + 2 * plot_w + gap + 30 + legend_w, top + 24 + plot_h + 50, 3, 255);
    const uint8_t ink[3] = {40, 40, 40}, grid[3] = {220, 220, 220};
    static const uint8_t palette[][3] = {{200, 60, 50},  {40, 110, 200}, {40, 150, 80},  {210, 140, 20},
                                         {130, 70, 170}, {30, 160, 170}, {120, 120, 120}};
    image::draw_text(im, left, 8, "part recall@10 against sketch noise", 2, ink);
    const auto summary = summarise_recall(r, p);
    float lo = r.levels.empty() ? 0.0f : r.levels.front().level, hi = lo;
    for (const RecallLevel& l : r.levels) lo = std::min(lo, l.level), hi = std::max(hi, l.level);
    hi = std::max(hi, lo + 1e-3f);
    const int y0 = top + 24;
    auto to_y = [&](double v) { return y0 + plot_h - int(double(plot_h) * std::clamp(v, 0.0, 1.0)); };
    for (int panel = 0; panel < 2; ++panel) {
        const int px = left + panel * (plot_w + gap);
        image::draw_text(im, px, top, panel == 0 ? "sketch alone" : "with context", 1, ink);
        for (int g = 0; g <= 4; ++g) {
            const int y = y0 + plot_h - g * plot_h / 4;
            for (int x = px; x < px + plot_w; ++x) image::put_pixel(im, x, y, grid);
            char label[8];
            std::snprintf(label, sizeof label, "%.2f", double(g) / 4.0);
            image::draw_text(im, px - 42, y - 4, label, 1, ink);
        }
        auto to_x = [&](float level) { return px + 16 + int(float(plot_w - 32) * (level - lo) / (hi - lo)); };
        for (const RecallLevel& l : r.levels) {
            char label[16];
            std::snprintf(label, sizeof label, "%.1f", double(l.level));
            image::draw_text(im, to_x(l.level) - 8, y0 + plot_h + 8, label, 1, ink);
        }
        image::draw_text(im, px + plot_w / 2 - 40, y0 + plot_h + 26, "sketch noise", 1, ink);
        int k = 0;
        for (const auto& [c, levels] : summary) {
            const uint8_t* colour = palette[k++ % 7];
            const int shift = 2 * k - 6;  // the bars of different classes side by side
            for (size_t l = 0; l < levels.size(); ++l) {
                const MeanInterval& m = panel == 0 ? levels[l].at10 : levels[l].at10_context;
                const int x = to_x(r.levels[l].level) + shift, y = to_y(m.mean);
                image::draw_marker(im, x, y, 2, colour);
                image::draw_line(im, x, to_y(m.low), x, to_y(m.high), colour);
                if (l > 0) {
                    const MeanInterval& prev = panel == 0 ? levels[l - 1].at10 : levels[l - 1].at10_context;
                    image::draw_line(im, to_x(r.levels[l - 1].level) + shift, to_y(prev.mean), x, y, colour);
                }
            }
        }
    }
    int k = 0;
    const int lx = left + 2 * plot_w + gap + 30;
    for (const auto& [c, levels] : summary) {
        const int ly = y0 + 10 + k * 18;
        for (int y = ly; y < ly + 10; ++y)
            for (int x = lx; x < lx + 10; ++x) image::put_pixel(im, x, y, palette[k % 7]);
        image::draw_text(im, lx + 16, ly + 1, database::class_name(c), 1, ink);
        ++k;
    }
    image::draw_text(im, lx, y0 + 10 + k * 18 + 10, "bars: 95%", 1, ink);
    image::draw_text(im, lx, y0 + 10 + k * 18 + 24, "interval", 1, ink);
    image::write_png(path, im);
}

image::Image8 recall_gallery(const retrieval::RetrievalIndex& ix, const RecallResult& r, const RecallParams& p,
                             size_t level, int per_class) {
    if (level >= r.levels.size())
        throw std::invalid_argument("recall gallery: no noise level " + std::to_string(level));
    const database::Database& db = ix.db();
    contours::ViewSphere sphere(ix.views());
    retrieval::SketchEncoder encoder(ix);
    const features::Describer& describer = encoder.describer();
    std::map<database::ObjectClass, int> shown;
    std::vector<features::LineImage> tiles;
    HumanSketchParams params = p.sketch;
    params.level = r.levels[level].level;
    for (const RecallQuery& q : r.levels[level].queries) {
        if (shown[q.object_class]++ >= per_class) continue;
        // The level's index among params.levels is its seed's (evaluate_recall keeps the order).
        const features::Sketch sketch = query_sketch(ix, q, params, sketch_seed(p.seed, q, level));
        tiles.push_back(describer.normalize_sketch(sketch));
        tiles.push_back(describer.draw(db.models[q.model].parts[q.part].mesh, {sphere[q.view]}).front());
        tiles.push_back(
            describer.draw(db.models[q.first_alone.model].parts[q.first_alone.part].mesh, {sphere[q.view]}).front());
    }
    std::vector<std::span<const uint8_t>> masks;
    for (const features::LineImage& t : tiles) masks.push_back(t.pixels);
    constexpr int kTile = 160, kHeader = 28;
    const image::Image8 sheet = image::contact_sheet(masks, describer.params().normalize.size, kTile, 3);
    image::Image8 out(sheet.width, sheet.height + kHeader, 3, 255);
    for (int y = 0; y < sheet.height; ++y)
        for (int x = 0; x < sheet.width; ++x) std::fill_n(out.at(x, y + kHeader), 3, *sheet.at(x, y));
    const uint8_t ink[3] = {40, 40, 40};
    const char* headers[3] = {"sketch", "its part", "first found"};
    for (int i = 0; i < 3; ++i) image::draw_text(out, i * kTile + 8, 8, headers[i], 2, ink);
    return out;
}

}  // namespace s2d::evaluation
