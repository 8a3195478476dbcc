#pragma once
// Percentile bootstrap intervals of a mean, the intervals every table of the evaluation prints
// (clicks, recall): resample the values with replacement, take the mean of each resample, and
// read the 2.5th and 97.5th percentiles of those means. Paired differences are the mean of the
// per-pair differences, so they go through the same function.
#include <cstdint>
#include <span>
#include <vector>

namespace s2d::evaluation {

struct MeanInterval {
    double mean = 0.0, low = 0.0, high = 0.0;
    bool excludes_zero() const { return low > 0.0 || high < 0.0; }
};

// The mean of `values` and its bootstrap 95% interval over `resamples` resamples (at least
// one), drawn from a generator seeded with `seed`; all zero when `values` is empty.
MeanInterval bootstrap_mean(std::span<const double> values, int resamples, uint64_t seed);

// The value at quantile q (0..1) of v, nearest rank.
double percentile(std::vector<double> v, double q);

}  // namespace s2d::evaluation
