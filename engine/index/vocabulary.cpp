#include "engine/index/vocabulary.h"

#include <algorithm>
#include <limits>
#include <random>
#include <stdexcept>

namespace s2d::index {
namespace {

float squared_distance(const float* a, const float* b, int dims) {
    float s = 0.0f;
#pragma omp simd reduction(+ : s)
    for (int i = 0; i < dims; ++i) {
        float d = a[i] - b[i];
        s += d * d;
    }
    return s;
}

// Nearest centroid by brute force; ties go to the lower index.
uint32_t nearest(const float* x, const std::vector<float>& centroids, int dims, float* distance) {
    const int k = int(centroids.size() / size_t(dims));
    float best = std::numeric_limits<float>::infinity();
    uint32_t best_i = 0;
    for (int c = 0; c < k; ++c) {
        float d = squared_distance(x, centroids.data() + size_t(c) * dims, dims);
        if (d < best) {
            best = d;
            best_i = uint32_t(c);
        }
    }
    if (distance) *distance = best;
    return best_i;
}

}  // namespace

void assign_words(const Vocabulary& vocabulary, std::span<const float> features, std::span<uint32_t> words) {
    const int dims = vocabulary.dims;
    const long long count = (long long)(features.size() / size_t(dims));
    if (words.size() < size_t(count)) throw std::invalid_argument("assign_words: output too small");
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < count; ++i) words[size_t(i)] = nearest(features.data() + size_t(i) * dims, vocabulary.centroids, dims, nullptr);
}

std::vector<uint32_t> assign_words(const Vocabulary& vocabulary, std::span<const float> features) {
    std::vector<uint32_t> words(features.size() / size_t(vocabulary.dims));
    assign_words(vocabulary, features, words);
    return words;
}

Vocabulary train_vocabulary(std::span<const float> features, int dims, const KMeansParams& params, KMeansReport* report) {
    const size_t n = features.size() / size_t(dims);
    const int k = params.words;
    if (k < 1) throw std::invalid_argument("a vocabulary needs at least one word");
    if (n < size_t(k))
        throw std::invalid_argument("k-means needs at least as many features (" + std::to_string(n) + ") as words (" +
                                    std::to_string(k) + ")");
    std::mt19937_64 rng(params.seed);
    Vocabulary v;
    v.dims = dims;
    v.centroids.reserve(size_t(k) * dims);
    auto feature = [&](size_t i) { return features.data() + i * size_t(dims); };

    // k-means++: each next centre is drawn with probability proportional to D(x)^2.
    std::vector<float> d2(n);
    size_t first = std::uniform_int_distribution<size_t>(0, n - 1)(rng);
    v.centroids.insert(v.centroids.end(), feature(first), feature(first) + dims);
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < (long long)n; ++i) d2[size_t(i)] = squared_distance(feature(size_t(i)), v.centroids.data(), dims);
    for (int c = 1; c < k; ++c) {
        double total = 0.0;
        for (float d : d2) total += d;
        size_t pick = 0;
        if (total > 0.0) {
            double r = std::uniform_real_distribution<double>(0.0, total)(rng);
            double acc = 0.0;
            for (pick = 0; pick + 1 < n; ++pick) {
                acc += d2[pick];
                if (acc >= r) break;
            }
        } else {
            pick = std::uniform_int_distribution<size_t>(0, n - 1)(rng);
        }
        v.centroids.insert(v.centroids.end(), feature(pick), feature(pick) + dims);
        const float* centre = v.centroids.data() + size_t(c) * dims;
#pragma omp parallel for schedule(static)
        for (long long i = 0; i < (long long)n; ++i)
            d2[size_t(i)] = std::min(d2[size_t(i)], squared_distance(feature(size_t(i)), centre, dims));
    }

    // Lloyd iterations.
    std::vector<uint32_t> assignment(n);
    std::vector<float> distance(n);
    KMeansReport local;
    KMeansReport& r = report ? *report : local;
    r = {};
    for (int it = 0; it < params.max_iterations; ++it) {
        double inertia = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : inertia)
        for (long long i = 0; i < (long long)n; ++i) {
            assignment[size_t(i)] = nearest(feature(size_t(i)), v.centroids, dims, &distance[size_t(i)]);
            inertia += distance[size_t(i)];
        }
        r.inertia.push_back(inertia);
        if (it > 0) {
            double previous = r.inertia[r.inertia.size() - 2];
            if (previous - inertia <= params.tolerance * previous) break;
        }
        std::vector<double> sums(size_t(k) * dims, 0.0);
        std::vector<size_t> counts(size_t(k), 0);
        for (size_t i = 0; i < n; ++i) {
            uint32_t c = assignment[i];
            ++counts[c];
            const float* x = feature(i);
            for (int d = 0; d < dims; ++d) sums[size_t(c) * dims + d] += x[d];
        }
        for (int c = 0; c < k; ++c) {
            if (counts[size_t(c)] == 0) {
                // An empty cluster takes the feature farthest from its centre, which can only
                // lower the inertia; the feature then no longer counts as farthest.
                size_t worst = size_t(std::max_element(distance.begin(), distance.end()) - distance.begin());
                std::copy(feature(worst), feature(worst) + dims, v.centroids.begin() + std::ptrdiff_t(size_t(c) * dims));
                distance[worst] = 0.0f;
                ++r.reseeded;
                continue;
            }
            for (int d = 0; d < dims; ++d)
                v.centroids[size_t(c) * dims + d] = float(sums[size_t(c) * dims + d] / double(counts[size_t(c)]));
        }
    }
    return v;
}

}  // namespace s2d::index
