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
__attribute__((target("avx2,fma"))) void lower_distances_avx2(const float* x, size_t b, size_t e, int dims, const float* c, float* d2) {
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

void lower_distances(const float* x, size_t n, int dims, const float* centre, float* d2) {
    auto kernel = cpu_has_avx2_fma() ? lower_distances_avx2 : lower_distances_baseline;
    const long long chunks = (long long)((n + 4095) / 4096);
#pragma omp parallel for schedule(static)
    for (long long c = 0; c < chunks; ++c) kernel(x, size_t(c) * 4096, std::min(n, size_t(c + 1) * 4096), dims, centre, d2);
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

// Word assignment as a small matrix product: argmin_c |x - c|^2 = argmin_c (|c|^2 - 2 x.c).
// Centroids are regrouped in blocks of kLanes, stored dimension-major inside a block, so the
// inner loop multiplies one feature value by kLanes centroid values at once (vectorised), and
// kRows features share every load of a block. Compiled for AVX2+FMA with a generic fallback
// chosen at run time, so the binary still runs on any x86-64.
constexpr int kLanes = 16;
constexpr int kRows = 4;

struct BlockedVocabulary {
    int dims = 0, words = 0, blocks = 0;
    std::vector<float> blocked;  // blocks by dims by kLanes
    std::vector<float> norms;    // blocks * kLanes; +inf for padding lanes
};

BlockedVocabulary block(const Vocabulary& v) {
    BlockedVocabulary b;
    b.dims = v.dims;
    b.words = v.size();
    b.blocks = (b.words + kLanes - 1) / kLanes;
    b.blocked.assign(size_t(b.blocks) * b.dims * kLanes, 0.0f);
    b.norms.assign(size_t(b.blocks) * kLanes, std::numeric_limits<float>::infinity());
    for (int c = 0; c < b.words; ++c) {
        float n2 = 0.0f;
        for (int d = 0; d < b.dims; ++d) {
            float x = v.centroids[size_t(c) * b.dims + d];
            b.blocked[(size_t(c / kLanes) * b.dims + d) * kLanes + size_t(c % kLanes)] = x;
            n2 += x * x;
        }
        b.norms[size_t(c)] = n2;
    }
    return b;
}

// The nearest word of kRows features (x: kRows by dims, padded by the caller). The body is
// compiled twice, for AVX2+FMA and for baseline x86-64, and chosen by what the CPU supports
// (GCC's target_clones("arch=...") would test for that exact CPU model instead).

template <int Variant>
__attribute__((always_inline)) inline void nearest_rows_impl(const BlockedVocabulary& b, const float* x, uint32_t* out) {
    float best[kRows];
    uint32_t best_word[kRows];
    for (int r = 0; r < kRows; ++r) {
        best[r] = std::numeric_limits<float>::infinity();
        best_word[r] = 0;
    }
    const int dims = b.dims;
    for (int blk = 0; blk < b.blocks; ++blk) {
        // kRows x kLanes accumulators held in eight 8-wide vector registers (GCC vector
        // extensions; plain arrays were kept in memory by the compiler).
        typedef float v8 __attribute__((vector_size(32)));
        static_assert(kRows == 4 && kLanes == 16, "the kernel below is written out for 4 x 16");
        v8 a00 = {}, a01 = {}, a10 = {}, a11 = {}, a20 = {}, a21 = {}, a30 = {}, a31 = {};
        const float* base = b.blocked.data() + size_t(blk) * size_t(dims) * kLanes;
        const float *x0 = x, *x1 = x + dims, *x2 = x + 2 * dims, *x3 = x + 3 * dims;
        for (int d = 0; d < dims; ++d) {
            v8 c0, c1;
            __builtin_memcpy(&c0, base + size_t(d) * kLanes, sizeof c0);
            __builtin_memcpy(&c1, base + size_t(d) * kLanes + 8, sizeof c1);
            a00 += x0[d] * c0;
            a01 += x0[d] * c1;
            a10 += x1[d] * c0;
            a11 += x1[d] * c1;
            a20 += x2[d] * c0;
            a21 += x2[d] * c1;
            a30 += x3[d] * c0;
            a31 += x3[d] * c1;
        }
        float acc[kRows][kLanes];
        for (int j = 0; j < 8; ++j) {
            acc[0][j] = a00[j];
            acc[0][j + 8] = a01[j];
            acc[1][j] = a10[j];
            acc[1][j + 8] = a11[j];
            acc[2][j] = a20[j];
            acc[2][j + 8] = a21[j];
            acc[3][j] = a30[j];
            acc[3][j + 8] = a31[j];
        }
        const float* norms = b.norms.data() + size_t(blk) * kLanes;
        for (int r = 0; r < kRows; ++r)
            for (int j = 0; j < kLanes; ++j) {
                float score = norms[j] - 2.0f * acc[r][j];
                if (score < best[r]) {  // strict: the lower index wins a tie
                    best[r] = score;
                    best_word[r] = uint32_t(blk * kLanes + j);
                }
            }
    }
    for (int r = 0; r < kRows; ++r) out[r] = best_word[r];
}

__attribute__((target("avx2,fma"))) void nearest_rows_avx2(const BlockedVocabulary& b, const float* x, uint32_t* out) {
    nearest_rows_impl<1>(b, x, out);
}

void nearest_rows_baseline(const BlockedVocabulary& b, const float* x, uint32_t* out) { nearest_rows_impl<0>(b, x, out); }

using NearestRows = void (*)(const BlockedVocabulary&, const float*, uint32_t*);

NearestRows nearest_rows_for_this_cpu() { return cpu_has_avx2_fma() ? nearest_rows_avx2 : nearest_rows_baseline; }

}  // namespace

void assign_words(const Vocabulary& vocabulary, std::span<const float> features, std::span<uint32_t> words) {
    const int dims = vocabulary.dims;
    const long long count = (long long)(features.size() / size_t(dims));
    if (words.size() < size_t(count)) throw std::invalid_argument("assign_words: output too small");
    if (vocabulary.size() == 0) throw std::invalid_argument("assign_words: empty vocabulary");
    BlockedVocabulary blocked = block(vocabulary);
    const NearestRows nearest_rows = nearest_rows_for_this_cpu();
    const long long groups = (count + kRows - 1) / kRows;
#pragma omp parallel for schedule(static) if (groups > 8)
    for (long long g = 0; g < groups; ++g) {
        long long first = g * kRows;
        int rows = int(std::min<long long>(kRows, count - first));
        uint32_t found[kRows];
        if (rows == kRows) {
            nearest_rows(blocked, features.data() + size_t(first) * dims, found);
        } else {  // the tail, padded with zero features whose words are dropped
            std::vector<float> padded(size_t(kRows) * dims, 0.0f);
            std::copy_n(features.data() + size_t(first) * dims, size_t(rows) * dims, padded.data());
            nearest_rows(blocked, padded.data(), found);
        }
        std::copy_n(found, rows, words.data() + first);
    }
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
        lower_distances(features.data(), n, dims, v.centroids.data() + size_t(c) * dims, d2.data());
    }

    // Lloyd iterations.
    std::vector<uint32_t> assignment(n);
    std::vector<float> distance(n);
    KMeansReport local;
    KMeansReport& r = report ? *report : local;
    r = {};
    for (int it = 0; it < params.max_iterations; ++it) {
        assign_words(v, features, assignment);
        double inertia = 0.0;
#pragma omp parallel for schedule(static) reduction(+ : inertia)
        for (long long i = 0; i < (long long)n; ++i) {
            distance[size_t(i)] = squared_distance(feature(size_t(i)), v.centroids.data() + size_t(assignment[size_t(i)]) * dims, dims);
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
