#include "engine/index/vocabulary.h"

#include "engine/index/word_search.h"
#include "engine/io/stopped.h"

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

// d2[i] = min(d2[i], |x_i - centre|^2) for features [begin, end): the k-means++ seeding
// update, compiled for AVX2+FMA and for baseline x86-64 like the assignment kernel below.
__attribute__((always_inline)) inline void lower_distances_impl(const float* x, size_t begin, size_t end, int dims,
                                                                const float* centre, float* d2) {
    for (size_t i = begin; i < end; ++i) {
        const float* p = x + i * size_t(dims);
        float s = 0.0f;
#pragma omp simd reduction(+ : s)
        for (int k = 0; k < dims; ++k) s += (p[k] - centre[k]) * (p[k] - centre[k]);
        d2[i] = std::min(d2[i], s);
    }
}
__attribute__((target("avx2,fma"))) void lower_distances_avx2(const float* x, size_t b, size_t e, int dims,
                                                              const float* c, float* d2) {
    lower_distances_impl(x, b, e, dims, c, d2);
}
void lower_distances_baseline(const float* x, size_t b, size_t e, int dims, const float* c, float* d2) {
    lower_distances_impl(x, b, e, dims, c, d2);
}

bool cpu_has_avx2_fma() {
    static const bool has = [] {
        __builtin_cpu_init();
        return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
    }();
    return has;
}

using LowerDistances = void (*)(const float*, size_t, size_t, int, const float*, float*);

// k-means++ seeding (each next centre drawn with probability proportional to D(x)^2), exactly as
// the plain algorithm draws it, with the work it cannot change left out. Every feature
// remembers the centre nearest to it; a new centre c can only come nearer to a feature x held
// by centre a when |c - a| < 2 |x - a| (triangle inequality), so a whole group is skipped when
// |c - a| is at least twice its farthest member's distance. The test carries a margin far above
// float rounding and the distances that are computed are computed by the plain update's own
// kernel, so D(x)^2, and every draw, are the plain algorithm's bit for bit. The running total
// is summed in the plain order (the draw depends on its rounding); the draw's scan starts from
// the prefix sum recorded at the start of the chunk the draw falls in.
std::vector<float> seed_centres(std::span<const float> features, int dims, int k, std::mt19937_64& rng,
                                const std::stop_token& stop) {
    const size_t n = features.size() / size_t(dims);
    const LowerDistances kernel = cpu_has_avx2_fma() ? lower_distances_avx2 : lower_distances_baseline;
    auto feature = [&](size_t i) { return features.data() + i * size_t(dims); };
    std::vector<float> centroids;
    centroids.reserve(size_t(k) * size_t(dims));
    const size_t first = std::uniform_int_distribution<size_t>(0, n - 1)(rng);
    centroids.insert(centroids.end(), feature(first), feature(first) + dims);
    std::vector<float> d2(n);
#pragma omp parallel for schedule(static)
    for (long long i = 0; i < (long long)n; ++i)
        d2[size_t(i)] = squared_distance(feature(size_t(i)), centroids.data(), dims);

    std::vector<std::vector<uint32_t>> members(static_cast<size_t>(k));  // the features each centre holds
    std::vector<float> farthest(size_t(k), 0.0f);                        // the largest D(x)^2 among them
    members[0].resize(n);
    for (size_t i = 0; i < n; ++i) members[0][i] = uint32_t(i);
    farthest[0] = n ? *std::max_element(d2.begin(), d2.end()) : 0.0f;
    constexpr size_t kChunk = 4096;
    std::vector<double> prefix((n + kChunk - 1) / kChunk + 1);  // running total before each chunk
    std::vector<double> reach(static_cast<size_t>(k));
    for (int c = 1; c < k; ++c) {
        if (c % 64 == 0) throw_if_stopped(stop);
        double total = 0.0;
        for (size_t i = 0; i < n; ++i) {
            if (i % kChunk == 0) prefix[i / kChunk] = total;
            total += d2[i];
        }
        size_t pick = 0;
        if (total > 0.0) {
            double r = std::uniform_real_distribution<double>(0.0, total)(rng);
            // The plain scan adds d2 from the start until the sum reaches r; it cannot have
            // reached r before the first chunk whose running total at its end reaches it.
            size_t chunk = 0;
            while (chunk + 1 < prefix.size() - 1 && prefix[chunk + 1] < r) ++chunk;
            double acc = prefix[chunk];
            for (pick = chunk * kChunk; pick + 1 < n; ++pick) {
                acc += d2[pick];
                if (acc >= r) break;
            }
        } else {
            pick = std::uniform_int_distribution<size_t>(0, n - 1)(rng);
        }
        centroids.insert(centroids.end(), feature(pick), feature(pick) + dims);
        const float* centre = centroids.data() + size_t(c) * size_t(dims);
        // Per old centre: the D(x)^2 below which its features cannot come nearer to the new
        // one, |c - a|^2 / 4 less a margin (negative: every member is tried).
        for (int a = 0; a < c; ++a) {
            double e = 0.0;
            for (int d = 0; d < dims; ++d) {
                double diff = double(centre[d]) - double(centroids[size_t(a) * dims + d]);
                e += diff * diff;
            }
            double half = (std::sqrt(e) - 1e-6) / (2.0 * (1.0 + 1e-3));
            reach[size_t(a)] = half > 0.0 ? half * half : -1.0;
        }
        std::vector<std::vector<uint32_t>> moved(static_cast<size_t>(c));
#pragma omp parallel for schedule(dynamic, 8)
        for (int a = 0; a < c; ++a) {
            if (double(farthest[size_t(a)]) <= reach[size_t(a)]) continue;  // none can move
            std::vector<uint32_t>& held = members[size_t(a)];
            size_t kept = 0;
            float far = 0.0f;
            for (uint32_t i : held) {
                if (double(d2[i]) > reach[size_t(a)]) {
                    const float before = d2[i];
                    kernel(features.data(), i, i + 1, dims, centre, d2.data());
                    if (d2[i] < before) {
                        moved[size_t(a)].push_back(i);
                        continue;
                    }
                }
                held[kept++] = i;
                far = std::max(far, d2[i]);
            }
            held.resize(kept);
            farthest[size_t(a)] = far;
        }
        std::vector<uint32_t>& mine = members[size_t(c)];
        for (const auto& m : moved) mine.insert(mine.end(), m.begin(), m.end());
        float far = 0.0f;
        for (uint32_t i : mine) far = std::max(far, d2[i]);
        farthest[size_t(c)] = far;
    }
    return centroids;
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
    if (words.size() < features.size() / size_t(vocabulary.dims))
        throw std::invalid_argument("assign_words: output too small");
    if (vocabulary.size() == 0) throw std::invalid_argument("assign_words: empty vocabulary");
    // Both searches give the same words; the pruned one pays for grouping the words first
    // (~15 ms for 2,500), which only a few thousand features repay.
    const size_t count = features.size() / size_t(vocabulary.dims);
    const bool prune = count * size_t(vocabulary.size()) > size_t(8) << 20;
    WordSearch search(vocabulary, prune);
    if (prune)
        search.nearest(features, words);
    else
        search.nearest_exhaustive(features, words);
}

uint32_t nearest_word_reference(const Vocabulary& vocabulary, std::span<const float> feature, float* distance) {
    return nearest(feature.data(), vocabulary.centroids, vocabulary.dims, distance);
}

bool assign_words_uses_fma() { return cpu_has_avx2_fma(); }

std::vector<uint32_t> assign_words(const Vocabulary& vocabulary, std::span<const float> features) {
    std::vector<uint32_t> words(features.size() / size_t(vocabulary.dims));
    assign_words(vocabulary, features, words);
    return words;
}

Vocabulary train_vocabulary(std::span<const float> features, int dims, const KMeansParams& params,
                            KMeansReport* report) {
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

    // k-means++ (Arthur & Vassilvitskii 2007).
    v.centroids = seed_centres(features, dims, k, rng, params.stop);

    // Lloyd iterations.
    std::vector<uint32_t> assignment(n);
    std::vector<float> distance(n);
    KMeansReport local;
    KMeansReport& r = report ? *report : local;
    r = {};
    for (int it = 0; it < params.max_iterations; ++it) {
        throw_if_stopped(params.stop);
        WordSearch(v).nearest(features, assignment);
        double inertia = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : inertia)
        for (long long i = 0; i < (long long)n; ++i) {
            distance[size_t(i)] =
                squared_distance(feature(size_t(i)), v.centroids.data() + size_t(assignment[size_t(i)]) * dims, dims);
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
                std::copy(feature(worst), feature(worst) + dims,
                          v.centroids.begin() + std::ptrdiff_t(size_t(c) * dims));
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
