#include "engine/evaluation/bootstrap.h"

#include <algorithm>
#include <random>

namespace s2d::evaluation {

double percentile(std::vector<double> v, double q) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v[size_t(q * double(v.size() - 1) + 0.5)];
}

MeanInterval bootstrap_mean(std::span<const double> values, int resamples, uint64_t seed) {
    MeanInterval m;
    const size_t n = values.size();
    if (n == 0) return m;
    for (double v : values) m.mean += v;
    m.mean /= double(n);
    std::mt19937_64 rng(seed);
    std::uniform_int_distribution<size_t> pick(0, n - 1);
    std::vector<double> means;
    means.reserve(size_t(std::max(1, resamples)));
    for (int r = 0; r < std::max(1, resamples); ++r) {
        double sum = 0.0;
        for (size_t i = 0; i < n; ++i) sum += values[pick(rng)];
        means.push_back(sum / double(n));
    }
    m.low = percentile(means, 0.025);
    m.high = percentile(means, 0.975);
    return m;
}

}  // namespace s2d::evaluation
