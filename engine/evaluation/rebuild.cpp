#include "engine/evaluation/rebuild.h"

#include <algorithm>
#include <cstdio>
#include <random>
#include <sstream>

#include "engine/evaluation/part_similarity.h"
#include "engine/geometry/shape_distribution.h"
#include "engine/session/line_drawing.h"
#include "engine/session/session.h"

namespace s2d::evaluation {
namespace {

using nlohmann::json;

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1) + 0.5)];
}

json stroke_step(const features::Stroke& s) {
    json pts = json::array();
    for (glm::vec2 p : s.points) pts.push_back({p.x, p.y});
    return {{"op", "stroke"}, {"points", pts}};
}

}  // namespace

bool close_enough(const database::Part& candidate, const database::Part& target, const RebuildParams& p) {
    if (!database::labels_compatible(target.label, candidate.label)) return false;
    if (candidate.d2.size() != target.d2.size()) return false;
    glm::vec3 d = glm::abs(box_proportions(candidate) - box_proportions(target));
    return geometry::d2_distance(candidate.d2, target.d2) <= p.d2_tolerance && d.y <= p.shape_tolerance && d.z <= p.shape_tolerance;
}

RebuildResult evaluate_rebuilds(const retrieval::RetrievalIndex& ix, const RebuildParams& p) {
    const database::Database& db = ix.db();
    RebuildResult result;
    std::mt19937_64 rng(p.seed);
    for (database::ObjectClass c : database::kAllClasses) {
        std::vector<uint32_t> models;
        for (uint32_t m = 0; m < db.models.size(); ++m)
            if (db.models[m].object_class == c && db.models[m].parts.size() >= 2) models.push_back(m);
        if (models.empty()) continue;
        std::shuffle(models.begin(), models.end(), rng);
        if (int(models.size()) > p.designs_per_class) models.resize(size_t(p.designs_per_class));
        const int group = database::class_group(c);
        for (auto lambdas : p.lambdas) {
            double total_clicks = 0.0;
            for (uint32_t target : models) {
                const database::Model& t = db.models[target];
                session::Session s(ix);
                s.apply({{"op", "class"}, {"class", database::class_name(c)}});
                s.apply({{"op", "view"}, {"azimuth", p.azimuth}, {"elevation", p.elevation}});
                s.apply({{"op", "lambda"}, {"lambda1", lambdas.first}, {"lambda2", lambdas.second}});
                s.apply({{"op", "top"}, {"top", p.browse + t.parts.size()}});
                for (uint32_t k = 0; k < t.parts.size(); ++k) {
                    const database::Part& part = t.parts[k];
                    if (part.counterpart >= 0 && uint32_t(part.counterpart) < k) continue;  // R3 places it
                    s.apply({{"op", "label"}, {"label", part.label}});
                    features::Sketch sk = session::trace_strokes(session::canvas_line_drawing(part.mesh, session::canvas_of(s.state())),
                                                                 {.seed = rng()});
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
                        if (close_enough(cp, part, p)) {
                            chosen = cand.part;
                            break;
                        }
                        float d = part_shape_distance(cp, part);
                        if (d < closest_d) closest_d = d, closest = cand.part;
                    }
                    if (!chosen) chosen = closest;
                    total_clicks += clicks;
                    if (lambdas == p.lambdas.back()) {
                        result.retrieval_ms[group].push_back(s.state().last_retrieval_ms);
                        ++result.group_parts[group];
                        if (lambdas == p.lambdas.back()) ++result.parts[c];
                    }
                    if (!chosen) {
                        s.apply({{"op", "clear_sketch"}});  // nothing at all came back: the user gives up on this part
                        continue;
                    }
                    s.apply({{"op", "choose"},
                             {"rank", 0},
                             {"part", {{"model", db.models[chosen->model].name}, {"part", chosen->part}}}});
                    const assembly::Design& d = s.state().design;
                    for (const assembly::PlacedPart& placed : d.parts)
                        if (placed.mirror_of < 0 && placed.source == assembly::SourcePart{chosen->model, chosen->part} &&
                            lambdas == p.lambdas.back())
                            result.assembly_ms[group].push_back(placed.report.total_ms());
                }
            }
            result.clicks[c][lambdas] = total_clicks / double(models.size());
        }
        result.designs[c] = int(models.size());
    }
    return result;
}

std::string clicks_markdown(const RebuildResult& r, const RebuildParams& p) {
    std::ostringstream out;
    out << "| class | designs | parts sketched |";
    for (auto [l1, l2] : p.lambdas) out << " clicks, lambda = (" << l1 << ", " << l2 << ") |";
    out << "\n|---|---|---|";
    for (size_t i = 0; i < p.lambdas.size(); ++i) out << "---|";
    out << "\n";
    for (const auto& [c, by_lambda] : r.clicks) {
        char buf[64];
        out << "| " << database::class_name(c) << " | " << r.designs.at(c) << " | " << r.parts.at(c) << " |";
        for (auto l : p.lambdas) {
            std::snprintf(buf, sizeof buf, " %.1f |", by_lambda.at(l));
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
    out << "| class group | models / parts in the database | parts timed | retrieval median | retrieval p95 | assembly median | assembly p95 |\n"
           "|---|---|---|---|---|---|---|\n";
    for (const auto& [group, ms] : r.retrieval_ms) {
        char buf[256];
        auto a = r.assembly_ms.count(group) ? r.assembly_ms.at(group) : std::vector<double>{};
        std::snprintf(buf, sizeof buf, "| %s | %zu / %zu | %d | %.1f ms | %.1f ms | %.2f ms | %.2f ms |\n", database::class_group_name(group),
                      models[group], parts[group], r.group_parts.at(group), percentile(ms, 0.5), percentile(ms, 0.95), percentile(a, 0.5),
                      percentile(a, 0.95));
        out << buf;
    }
    return out.str();
}

}  // namespace s2d::evaluation
