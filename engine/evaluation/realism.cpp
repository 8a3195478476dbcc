#include "engine/evaluation/realism.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <set>

#include "engine/geometry/point_index.h"
#include "engine/geometry/sampling.h"

namespace s2d::evaluation {
namespace {

glm::vec3 quarter_turn(glm::vec3 p, int turns) {
    for (int k = 0; k < (turns & 3); ++k) p = {p.z, p.y, -p.x};
    return p;
}

double mean_nearest(const std::vector<glm::vec3>& from, const geometry::PointIndex& to, int turns) {
    double sum = 0.0;
    for (glm::vec3 p : from) {
        float d2 = 0.0f;
        to.nearest(quarter_turn(p, turns), &d2);
        sum += d2;
    }
    return from.empty() ? 0.0 : sum / double(from.size());
}

// Chamfer distance between a and b turned by `turns` quarter turns: a's points are turned back
// instead, so each cloud keeps one index.
double chamfer_turned(const RealismShape& a, const geometry::PointIndex& ia, const RealismShape& b,
                      const geometry::PointIndex& ib, int turns) {
    return mean_nearest(a.points, ib, (4 - turns) & 3) + mean_nearest(b.points, ia, turns);
}

double median(std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    size_t n = v.size();
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

}  // namespace

RealismShape realism_shape(const database::Model& model, size_t samples, uint64_t seed) {
    geometry::Mesh all;
    for (const database::Part& p : model.parts) geometry::append(all, p.mesh);
    RealismShape s;
    s.object_class = model.object_class;
    s.name = model.name;
    s.points = geometry::sample_surface(all, samples, seed);
    geometry::Bounds b = geometry::bounds(all);
    float diagonal = glm::length(b.extent());
    float scale = diagonal > 0.0f ? 1.0f / diagonal : 1.0f;
    for (glm::vec3& p : s.points) p = (p - b.center()) * scale;
    return s;
}

double chamfer_distance(const std::vector<glm::vec3>& a, const std::vector<glm::vec3>& b) {
    geometry::PointIndex ia(a), ib(b);
    return mean_nearest(a, ib, 0) + mean_nearest(b, ia, 0);
}

RealismResult measure_realism(const std::vector<RealismShape>& real, const std::vector<RealismShape>& candidates) {
    std::vector<std::unique_ptr<geometry::PointIndex>> ir(real.size()), ic(candidates.size());
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(real.size() + candidates.size()); ++i) {
        size_t k = size_t(i);
        if (k < real.size())
            ir[k] = std::make_unique<geometry::PointIndex>(real[k].points);
        else
            ic[k - real.size()] = std::make_unique<geometry::PointIndex>(candidates[k - real.size()].points);
    }
    const size_t none = std::numeric_limits<size_t>::max();
    std::vector<RealismMatch> matches(real.size());
    // Candidate j's nearest real model and its distance, for coverage.
    std::vector<size_t> candidate_nearest(candidates.size(), none);
    std::vector<double> candidate_best(candidates.size(), std::numeric_limits<double>::infinity());
    std::vector<std::vector<double>> cd(
        real.size(), std::vector<double>(candidates.size(), std::numeric_limits<double>::infinity()));
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(real.size()); ++i) {
        const RealismShape& r = real[size_t(i)];
        RealismMatch m;
        m.real = size_t(i);
        m.nearest_candidate = none;
        m.nearest_real = none;
        m.to_candidate = m.to_real = std::numeric_limits<double>::infinity();
        for (size_t j = 0; j < candidates.size(); ++j) {
            if (candidates[j].object_class != r.object_class) continue;
            for (int t = 0; t < 4; ++t) {
                double d = chamfer_turned(r, *ir[size_t(i)], candidates[j], *ic[j], t);
                cd[size_t(i)][j] = std::min(cd[size_t(i)][j], d);
                if (d < m.to_candidate) m.to_candidate = d, m.nearest_candidate = j, m.quarter_turns = t;
            }
        }
        for (size_t j = 0; j < real.size(); ++j) {
            if (j == size_t(i) || real[j].object_class != r.object_class) continue;
            double d = std::numeric_limits<double>::infinity();
            for (int t = 0; t < 4; ++t) d = std::min(d, chamfer_turned(r, *ir[size_t(i)], real[j], *ir[j], t));
            if (d < m.to_real) m.to_real = d, m.nearest_real = j;
        }
        matches[size_t(i)] = m;
    }
    for (size_t j = 0; j < candidates.size(); ++j)
        for (size_t i = 0; i < real.size(); ++i)
            if (cd[i][j] < candidate_best[j]) candidate_best[j] = cd[i][j], candidate_nearest[j] = i;

    RealismResult result;
    for (database::ObjectClass c : database::kAllClasses) {
        RealismClass rc;
        rc.object_class = c;
        std::vector<double> ratios, to_candidate, to_real;
        std::set<size_t> covered_by_candidates, covered_by_real;
        for (const RealismMatch& m : matches) {
            if (real[m.real].object_class != c) continue;
            ++rc.real;
            if (m.nearest_real == none || m.nearest_candidate == none) continue;
            ratios.push_back(m.to_candidate / std::max(m.to_real, 1e-12));
            to_candidate.push_back(m.to_candidate);
            to_real.push_back(m.to_real);
            covered_by_real.insert(m.nearest_real);
            result.matches.push_back(m);
        }
        for (size_t j = 0; j < candidates.size(); ++j)
            if (candidates[j].object_class == c) {
                ++rc.candidates;
                if (candidate_nearest[j] != none) covered_by_candidates.insert(candidate_nearest[j]);
            }
        if (ratios.empty()) continue;
        auto mean = [](const std::vector<double>& v) {
            double s = 0.0;
            for (double x : v) s += x;
            return s / double(v.size());
        };
        rc.median_ratio = median(ratios);
        rc.mmd_candidates = mean(to_candidate);
        rc.mmd_real = mean(to_real);
        rc.cov_candidates = double(covered_by_candidates.size()) / double(rc.real);
        rc.cov_real = double(covered_by_real.size()) / double(rc.real);
        result.classes.push_back(rc);
    }
    return result;
}

}  // namespace s2d::evaluation
