#include "engine/evaluation/rebuild.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>

#include "engine/evaluation/bootstrap.h"
#include "engine/evaluation/part_similarity.h"
#include "engine/geometry/shape_distribution.h"
#include "engine/session/session.h"

namespace s2d::evaluation {
namespace {

using nlohmann::json;

// The key of a part's variant in its model's recorded style (database/generator.cpp names
// them after the labels; both tails follow one "tail" choice).
std::string style_key(const std::string& label) { return label.ends_with("_tail") ? "tail" : label; }

// A seed for (target, part, trial) that does not depend on the lambdas: the runs are paired.
uint64_t sketch_seed(uint64_t seed, uint32_t model, uint32_t part, int trial) {
    uint64_t h = seed * 0x9E3779B97F4A7C15ull;
    for (uint64_t v : {uint64_t(model), uint64_t(part), uint64_t(trial)})
        h = (h ^ v) * 0xBF58476D1CE4E5B9ull + 0x94D049BB133111EBull;
    return h ^ (h >> 31);
}

json stroke_step(const features::Stroke& s) {
    json pts = json::array();
    for (glm::vec2 p : s.points) pts.push_back({p.x, p.y});
    return {{"op", "stroke"}, {"points", pts}};
}

}  // namespace

bool close_enough(const database::Part& candidate, const database::Part& target, const RebuildParams& p,
                  const nlohmann::json* candidate_style, const nlohmann::json* target_style) {
    if (!database::labels_compatible(target.label, candidate.label)) return false;
    if (candidate.d2.size() != target.d2.size()) return false;
    glm::vec3 d = glm::abs(box_proportions(candidate) - box_proportions(target));
    if (!(geometry::d2_distance(candidate.d2, target.d2) <= p.d2_tolerance && d.y <= p.shape_tolerance &&
          d.z <= p.shape_tolerance))
        return false;
    // A part of another style is not what the user is after, however close its geometry.
    if (p.match_style && candidate_style && target_style) {
        const std::string key = style_key(target.label);
        if (target_style->contains(key) && (*target_style)[key].is_string())
            return candidate_style->contains(key) && (*candidate_style)[key] == (*target_style)[key];
    }
    return true;
}

namespace {

// One rebuild of `target` with the sketches of `trial`.
DesignRun rebuild_once(const retrieval::RetrievalIndex& ix, const RebuildParams& p, uint32_t target, int trial,
                       Lambdas lambdas, bool timed, RebuildResult& result) {
    const database::Database& db = ix.db();
    const database::Model& t = db.models[target];
    const int group = database::class_group(t.object_class);
    const nlohmann::json* target_style = db.meta.style(t.name);
    DesignRun run{target, trial, 0, 0, 0, 0};
    session::SessionOptions options;
    options.scoring = p.scoring;
    options.nearby_views = p.nearby_views;
    session::Session s(ix, options);
    s.apply({{"op", "class"}, {"class", database::class_name(t.object_class)}});
    s.apply({{"op", "view"}, {"azimuth", p.azimuth}, {"elevation", p.elevation}});
    s.apply({{"op", "lambda"}, {"lambda1", lambdas.first}, {"lambda2", lambdas.second}});
    s.apply({{"op", "top"}, {"top", p.browse + t.parts.size()}});
    for (uint32_t k = 0; k < t.parts.size(); ++k) {
        const database::Part& part = t.parts[k];
        if (part.counterpart >= 0 && uint32_t(part.counterpart) < k) continue;  // R3 places it
        ++run.parts;
        if (p.take_suggestions) {
            // The suggestions of this part's label first: each one looked at is a click.
            std::optional<retrieval::PartRef> taken;
            const std::vector<retrieval::PartRef> offered = s.state().suggestions;
            for (const retrieval::PartRef& sp : offered) {
                const database::Part& cp = db.models[sp.model].parts[sp.part];
                if (sp.model == target || !database::labels_compatible(part.label, cp.label)) continue;
                ++run.clicks;
                if (close_enough(cp, part, p, db.meta.style(db.models[sp.model].name), target_style)) {
                    taken = sp;
                    break;
                }
            }
            if (taken) {
                ++run.suggested;
                s.apply(
                    {{"op", "suggestion"}, {"part", {{"model", db.models[taken->model].name}, {"part", taken->part}}}});
                continue;
            }
        }
        s.apply({{"op", "label"}, {"label", part.label}});
        features::Sketch sk =
            human_sketch(part.mesh, session::canvas_of(s.state()), p.sketch, sketch_seed(p.seed, target, k, trial));
        for (const features::Stroke& st : sk.strokes) s.apply(stroke_step(st));
        // Browse the candidates, the target's own parts held out.
        int clicks = 0;
        std::optional<retrieval::PartRef> chosen, closest;
        float closest_d = 1e9f;
        for (const retrieval::Candidate& cand : s.state().candidates) {
            if (cand.part.model == target) continue;
            if (size_t(clicks) >= p.browse) break;
            ++clicks;
            const database::Part& cp = db.models[cand.part.model].parts[cand.part.part];
            if (close_enough(cp, part, p, db.meta.style(db.models[cand.part.model].name), target_style)) {
                chosen = cand.part;
                break;
            }
            float d = part_shape_distance(cp, part);
            if (d < closest_d) closest_d = d, closest = cand.part;
        }
        if (!chosen) {
            ++run.capped;
            chosen = closest;
        }
        run.clicks += clicks;
        if (timed) {
            result.retrieval_ms[group].push_back(s.state().last_retrieval_ms);
            ++result.group_parts[group];
        }
        if (!chosen) {
            s.apply({{"op", "clear_sketch"}});  // nothing at all came back: the user gives up on this part
            continue;
        }
        s.apply({{"op", "choose"},
                 {"rank", 0},
                 {"part", {{"model", db.models[chosen->model].name}, {"part", chosen->part}}}});
        if (!timed) continue;
        for (const assembly::PlacedPart& placed : s.state().design.parts)
            if (placed.mirror_of < 0 && placed.source == assembly::SourcePart{chosen->model, chosen->part})
                result.assembly_ms[group].push_back(placed.report.total_ms());
    }
    return run;
}

}  // namespace

Acceptance calibrate_acceptance(const database::Database& db, const RebuildParams& p) {
    // Every same-label pair of parts of different models, or a seeded uniform sample of 40,000
    // of them (reservoir sampling: a PartNet-sized collection has billions of pairs, and only
    // the sample is ever held).
    constexpr size_t kMostPairs = 40000;
    std::map<std::string, std::vector<std::pair<uint32_t, uint32_t>>> by_label;
    for (uint32_t m = 0; m < db.models.size(); ++m)
        for (uint32_t k = 0; k < db.models[m].parts.size(); ++k)
            by_label[db.models[m].parts[k].label].push_back({m, k});
    std::vector<std::pair<const database::Part*, const database::Part*>> pairs;
    std::vector<std::pair<const nlohmann::json*, const nlohmann::json*>> styles;
    std::mt19937_64 rng(p.seed);
    uint64_t seen = 0;
    for (const auto& [label, parts] : by_label)
        for (size_t i = 0; i < parts.size(); ++i)
            for (size_t j = i + 1; j < parts.size(); ++j) {
                if (parts[i].first == parts[j].first) continue;
                const size_t at = ++seen <= kMostPairs ? pairs.size() : size_t(rng() % seen);
                if (at >= kMostPairs) continue;
                std::pair<const database::Part*, const database::Part*> pair{
                    &db.models[parts[i].first].parts[parts[i].second],
                    &db.models[parts[j].first].parts[parts[j].second]};
                std::pair<const nlohmann::json*, const nlohmann::json*> style{
                    db.meta.style(db.models[parts[i].first].name), db.meta.style(db.models[parts[j].first].name)};
                if (at == pairs.size())
                    pairs.push_back(pair), styles.push_back(style);
                else
                    pairs[at] = pair, styles[at] = style;
            }
    Acceptance a;
    a.d2_tolerance = p.d2_tolerance;
    a.pairs = pairs.size();
    if (pairs.empty()) return a;
    if (!db.meta.has_styles() && p.calibrated_pass_fraction > 0.0f) {
        // The D2 distances of the pairs whose proportions pass; the tolerance is the one that
        // admits the wanted share of all pairs.
        std::vector<float> d2;
        for (const auto& [x, y] : pairs) {
            if (x->d2.size() != y->d2.size()) continue;
            glm::vec3 d = glm::abs(box_proportions(*x) - box_proportions(*y));
            if (d.y <= p.shape_tolerance && d.z <= p.shape_tolerance) d2.push_back(geometry::d2_distance(x->d2, y->d2));
        }
        std::sort(d2.begin(), d2.end());
        const size_t wanted = size_t(double(p.calibrated_pass_fraction) * double(pairs.size()));
        if (!d2.empty()) a.d2_tolerance = d2[std::min(d2.size() - 1, std::max<size_t>(wanted, 1) - 1)];
        a.calibrated = true;
    }
    RebuildParams with = p;
    with.d2_tolerance = a.d2_tolerance;
    size_t pass = 0;
    for (size_t i = 0; i < pairs.size(); ++i)
        pass += close_enough(*pairs[i].first, *pairs[i].second, with, styles[i].first, styles[i].second);
    a.pass_fraction = double(pass) / double(pairs.size());
    return a;
}

RebuildResult evaluate_rebuilds(const retrieval::RetrievalIndex& ix, const RebuildParams& given) {
    const database::Database& db = ix.db();
    RebuildResult result;
    const Acceptance acceptance = calibrate_acceptance(db, given);
    RebuildParams p = given;
    p.d2_tolerance = acceptance.d2_tolerance;
    result.d2_tolerance = acceptance.d2_tolerance;
    result.calibrated = acceptance.calibrated;
    result.pass_fraction = acceptance.pass_fraction;
    std::mt19937_64 rng(p.seed);
    for (database::ObjectClass c : database::kAllClasses) {
        std::vector<uint32_t> models;
        for (uint32_t m = 0; m < db.models.size(); ++m)
            if (db.models[m].object_class == c && db.models[m].parts.size() >= 2) models.push_back(m);
        if (models.empty()) continue;
        std::shuffle(models.begin(), models.end(), rng);
        if (p.designs_per_class > 0 && int(models.size()) > p.designs_per_class)
            models.resize(size_t(p.designs_per_class));
        for (const Lambdas& lambdas : p.lambdas) {
            std::vector<DesignRun>& runs = result.runs[c][lambdas];
            for (uint32_t target : models)
                for (int trial = 0; trial < std::max(1, p.trials); ++trial)
                    runs.push_back(rebuild_once(ix, p, target, trial, lambdas, lambdas == p.lambdas.back(), result));
        }
    }
    return result;
}

PairedDifference paired_difference(const std::vector<DesignRun>& without, const std::vector<DesignRun>& with,
                                   int resamples, uint64_t seed) {
    PairedDifference d;
    const size_t n = std::min(without.size(), with.size());
    if (n == 0) return d;
    std::vector<double> diff(n);
    double base = 0.0;
    for (size_t i = 0; i < n; ++i) {
        diff[i] = double(with[i].excess() - without[i].excess());
        base += double(without[i].excess());
    }
    base /= double(n);
    const MeanInterval m = bootstrap_mean(diff, resamples, seed);
    d.mean = m.mean;
    d.low = m.low;
    d.high = m.high;
    d.relative = base > 0.0 ? d.mean / base : 0.0;
    return d;
}

PairedDifference lambda_difference(const std::map<Lambdas, std::vector<DesignRun>>& runs, const RebuildParams& p,
                                   size_t i) {
    return paired_difference(runs.at(p.lambdas.front()), runs.at(p.lambdas.at(i)), p.bootstrap_resamples, p.seed + i);
}

std::string clicks_markdown(const RebuildResult& r, const RebuildParams& p) {
    std::ostringstream out;
    auto name = [](Lambdas l) {
        std::ostringstream s;
        s << "(" << l.first << ", " << l.second << ")";
        return s.str();
    };
    out << "| class | designs x sketches | parts |";
    for (Lambdas l : p.lambdas) out << " lambda " << name(l) << ": clicks / excess / capped / suggested |";
    for (size_t i = 1; i < p.lambdas.size(); ++i)
        out << " excess " << name(p.lambdas[i]) << " - " << name(p.lambdas[0]) << " (95% CI) |";
    out << "\n|---|---|---|";
    for (size_t i = 0; i < 2 * p.lambdas.size() - 1; ++i) out << "---|";
    out << "\n";
    for (const auto& [c, by_lambda] : r.runs) {
        const std::vector<DesignRun>& first = by_lambda.at(p.lambdas.front());
        int parts = 0;
        for (const DesignRun& d : first) parts += d.parts;
        char buf[160];
        out << "| " << database::class_name(c) << " | " << first.size() << " | " << parts << " |";
        for (Lambdas l : p.lambdas) {
            double clicks = 0.0, excess = 0.0;
            int capped = 0, suggested = 0;
            for (const DesignRun& d : by_lambda.at(l))
                clicks += d.clicks, excess += d.excess(), capped += d.capped, suggested += d.suggested;
            const double n = std::max<double>(1.0, double(by_lambda.at(l).size()));
            std::snprintf(buf, sizeof buf, " %.2f / %.2f / %d / %d |", clicks / n, excess / n, capped, suggested);
            out << buf;
        }
        for (size_t i = 1; i < p.lambdas.size(); ++i) {
            PairedDifference d = lambda_difference(by_lambda, p, i);
            std::snprintf(buf, sizeof buf, " %+.2f (%+.2f, %+.2f), %+.0f%% |", d.mean, d.low, d.high,
                          100.0 * d.relative);
            out << buf;
        }
        out << "\n";
    }
    return out.str();
}

std::string timing_markdown(const RebuildResult& r, const database::Database& db) {
    std::map<int, size_t> models, parts;
    for (const database::Model& m : db.models) {
        ++models[database::class_group(m.object_class)];
        parts[database::class_group(m.object_class)] += m.parts.size();
    }
    std::ostringstream out;
    out << "| class group | models / parts in the database | parts timed | retrieval median | retrieval p95 | assembly "
           "median | assembly p95 |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const auto& [group, ms] : r.retrieval_ms) {
        char buf[256];
        auto a = r.assembly_ms.count(group) ? r.assembly_ms.at(group) : std::vector<double>{};
        std::snprintf(buf, sizeof buf, "| %s | %zu / %zu | %d | %.1f ms | %.1f ms | %.2f ms | %.2f ms |\n",
                      database::class_group_name(group), models[group], parts[group], r.group_parts.at(group),
                      percentile(ms, 0.5), percentile(ms, 0.95), percentile(a, 0.5), percentile(a, 0.95));
        out << buf;
    }
    return out.str();
}

}  // namespace s2d::evaluation
