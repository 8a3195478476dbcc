#include "engine/index/word_search.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>

namespace s2d::index {
namespace {

constexpr int kLanes = WordSearch::kLanes;
constexpr int kRows = 4;  // features measured together by the exhaustive kernel
using Blocks = WordSearch::Blocks;
typedef float v8 __attribute__((vector_size(32)));

// The two kernels, written out so the compiler keeps all eight accumulators in registers
// (plain arrays were kept in memory). Both compute every lane as the same chain of
// multiply-adds over the dimensions, from zero, so a word's score does not depend on which
// kernel, block or lane measured it. Each is compiled for AVX2+FMA and for baseline x86-64
// and chosen by what the CPU supports.

// Four features against one block: scores[r][lane].
__attribute__((always_inline)) inline void rows_by_block_impl(const Blocks& b, int blk, const float* x,
                                                              float scores[kRows][kLanes]) {
    const int dims = b.dims;
    v8 a00 = {}, a01 = {}, a10 = {}, a11 = {}, a20 = {}, a21 = {}, a30 = {}, a31 = {};
    const float* base = b.values.data() + size_t(blk) * size_t(dims) * kLanes;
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
    const float* norms = b.norms.data() + size_t(blk) * kLanes;
    for (int j = 0; j < 8; ++j) {
        // n - 2a has one rounding whether or not it is fused (2a is exact).
        scores[0][j] = norms[j] - 2.0f * a00[j];
        scores[0][j + 8] = norms[j + 8] - 2.0f * a01[j];
        scores[1][j] = norms[j] - 2.0f * a10[j];
        scores[1][j + 8] = norms[j + 8] - 2.0f * a11[j];
        scores[2][j] = norms[j] - 2.0f * a20[j];
        scores[2][j + 8] = norms[j + 8] - 2.0f * a21[j];
        scores[3][j] = norms[j] - 2.0f * a30[j];
        scores[3][j + 8] = norms[j + 8] - 2.0f * a31[j];
    }
}

// One feature against four blocks: scores[k][lane] for block blk[k].
__attribute__((always_inline)) inline void row_by_blocks_impl(const Blocks& b, const int blk[4], const float* x,
                                                              float scores[4][kLanes]) {
    const int dims = b.dims;
    v8 a00 = {}, a01 = {}, a10 = {}, a11 = {}, a20 = {}, a21 = {}, a30 = {}, a31 = {};
    const size_t stride = size_t(dims) * kLanes;
    const float *b0 = b.values.data() + size_t(blk[0]) * stride, *b1 = b.values.data() + size_t(blk[1]) * stride;
    const float *b2 = b.values.data() + size_t(blk[2]) * stride, *b3 = b.values.data() + size_t(blk[3]) * stride;
    for (int d = 0; d < dims; ++d) {
        const size_t at = size_t(d) * kLanes;
        v8 c00, c01, c10, c11, c20, c21, c30, c31;
        __builtin_memcpy(&c00, b0 + at, sizeof c00);
        __builtin_memcpy(&c01, b0 + at + 8, sizeof c01);
        __builtin_memcpy(&c10, b1 + at, sizeof c10);
        __builtin_memcpy(&c11, b1 + at + 8, sizeof c11);
        __builtin_memcpy(&c20, b2 + at, sizeof c20);
        __builtin_memcpy(&c21, b2 + at + 8, sizeof c21);
        __builtin_memcpy(&c30, b3 + at, sizeof c30);
        __builtin_memcpy(&c31, b3 + at + 8, sizeof c31);
        const float v = x[d];
        a00 += v * c00;
        a01 += v * c01;
        a10 += v * c10;
        a11 += v * c11;
        a20 += v * c20;
        a21 += v * c21;
        a30 += v * c30;
        a31 += v * c31;
    }
    const v8 acc[4][2] = {{a00, a01}, {a10, a11}, {a20, a21}, {a30, a31}};
    for (int k = 0; k < 4; ++k) {
        const float* norms = b.norms.data() + size_t(blk[k]) * kLanes;
        for (int j = 0; j < 8; ++j) {
            scores[k][j] = norms[j] - 2.0f * acc[k][0][j];
            scores[k][j + 8] = norms[j + 8] - 2.0f * acc[k][1][j];
        }
    }
}

__attribute__((target("avx2,fma"))) void rows_by_block_avx2(const Blocks& b, int blk, const float* x,
                                                            float s[kRows][kLanes]) {
    rows_by_block_impl(b, blk, x, s);
}
void rows_by_block_baseline(const Blocks& b, int blk, const float* x, float s[kRows][kLanes]) {
    rows_by_block_impl(b, blk, x, s);
}
__attribute__((target("avx2,fma"))) void row_by_blocks_avx2(const Blocks& b, const int blk[4], const float* x,
                                                            float s[4][kLanes]) {
    row_by_blocks_impl(b, blk, x, s);
}
void row_by_blocks_baseline(const Blocks& b, const int blk[4], const float* x, float s[4][kLanes]) {
    row_by_blocks_impl(b, blk, x, s);
}

struct Kernels {
    void (*rows_by_block)(const Blocks&, int, const float*, float[kRows][kLanes]);
    void (*row_by_blocks)(const Blocks&, const int[4], const float*, float[4][kLanes]);
};

const Kernels& kernels() {
    static const Kernels k = [] {
        __builtin_cpu_init();
        bool avx2 = __builtin_cpu_supports("avx2") && __builtin_cpu_supports("fma");
        return avx2 ? Kernels{rows_by_block_avx2, row_by_blocks_avx2}
                    : Kernels{rows_by_block_baseline, row_by_blocks_baseline};
    }();
    return k;
}

// Keeps the best (score, word): the lower score, and on equal scores the lower word, which is
// what a scan in word order with a strict comparison keeps.
struct Best {
    float score = std::numeric_limits<float>::infinity();
    uint32_t word = 0;
    void offer(float s, uint32_t w) {
        if (s < score || (s == score && w < word)) {
            score = s;
            word = w;
        }
    }
};

// Lays out `rows` (count by dims) in kLanes-word blocks, in the order given.
Blocks make_blocks(const float* rows, int dims, const std::vector<uint32_t>& order) {
    Blocks b;
    b.dims = dims;
    b.count = int(order.size());
    b.blocks = (b.count + kLanes - 1) / kLanes;
    b.values.assign(size_t(b.blocks) * size_t(dims) * kLanes, 0.0f);
    b.norms.assign(size_t(b.blocks) * kLanes, std::numeric_limits<float>::infinity());
    b.index.assign(size_t(b.blocks) * kLanes, std::numeric_limits<uint32_t>::max());
    for (int slot = 0; slot < b.count; ++slot) {
        const float* c = rows + size_t(order[size_t(slot)]) * size_t(dims);
        float n2 = 0.0f;
        for (int d = 0; d < dims; ++d) {
            b.values[(size_t(slot / kLanes) * dims + d) * kLanes + size_t(slot % kLanes)] = c[d];
            n2 += c[d] * c[d];
        }
        b.norms[size_t(slot)] = n2;
        b.index[size_t(slot)] = order[size_t(slot)];
    }
    return b;
}

// Orders words[lo, hi) so that consecutive runs of kLanes are tight groups: split along the
// principal axis (a few power iterations from the direction of the farthest word; the split
// only has to be good, not optimal), the first part a whole number of blocks.
void order_by_bisection(const float* c, int dims, std::vector<uint32_t>& words, size_t lo, size_t hi) {
    const size_t n = hi - lo;
    if (n <= size_t(kLanes)) return;
    std::vector<double> mean(size_t(dims), 0.0);
    for (size_t k = lo; k < hi; ++k)
        for (int d = 0; d < dims; ++d) mean[size_t(d)] += c[size_t(words[k]) * dims + d];
    for (double& m : mean) m /= double(n);
    auto centred = [&](size_t k, int d) { return double(c[size_t(words[k]) * dims + d]) - mean[size_t(d)]; };
    std::vector<double> axis(size_t(dims), 0.0), next(static_cast<size_t>(dims));
    double far = -1.0;
    for (size_t k = lo; k < hi; ++k) {
        double s = 0.0;
        for (int d = 0; d < dims; ++d) s += centred(k, d) * centred(k, d);
        if (s > far) {
            far = s;
            for (int d = 0; d < dims; ++d) axis[size_t(d)] = centred(k, d);
        }
    }
    for (int iteration = 0; iteration < 6 && far > 0.0; ++iteration) {
        std::fill(next.begin(), next.end(), 0.0);
        for (size_t k = lo; k < hi; ++k) {
            double s = 0.0;
            for (int d = 0; d < dims; ++d) s += centred(k, d) * axis[size_t(d)];
            for (int d = 0; d < dims; ++d) next[size_t(d)] += s * centred(k, d);
        }
        double length = std::sqrt(std::inner_product(next.begin(), next.end(), next.begin(), 0.0));
        if (!(length > 0.0)) break;
        for (int d = 0; d < dims; ++d) axis[size_t(d)] = next[size_t(d)] / length;
    }
    std::vector<std::pair<double, uint32_t>> projected;
    projected.reserve(n);
    for (size_t k = lo; k < hi; ++k) {
        double s = 0.0;
        for (int d = 0; d < dims; ++d) s += centred(k, d) * axis[size_t(d)];
        projected.push_back({s, words[k]});
    }
    std::sort(projected.begin(), projected.end());
    for (size_t k = 0; k < n; ++k) words[lo + k] = projected[k].second;
    size_t half = (n / 2 + kLanes - 1) / kLanes * kLanes;
    if (half >= n) half = n / 2;
    order_by_bisection(c, dims, words, lo, lo + half);
    order_by_bisection(c, dims, words, lo + half, hi);
}

float squared_length(const float* x, int dims) {
    float s = 0.0f;
    for (int d = 0; d < dims; ++d) s += x[d] * x[d];
    return s;
}

// The pruned search of four features (the tail's missing rows are zeros), compiled for AVX2
// and for baseline x86-64 like the kernels it calls. Returns the number of blocks measured.
__attribute__((always_inline)) inline size_t search_rows_impl(const Blocks& words_by_block_, const Blocks& centres_,
                                                              const std::vector<float>& radius_, float largest_norm2_,
                                                              int dims_, const float* x, int rows, uint32_t* out) {
    const int blocks = words_by_block_.blocks;
    // Each block centre's score against the four features (per-thread scratch: this runs once
    // per four features).
    thread_local std::vector<float> centre_score;
    thread_local std::vector<int> open;
    thread_local std::vector<float> bound;
    thread_local std::vector<uint8_t> open_flags;
    centre_score.resize(size_t(kRows) * size_t(blocks));
    open.resize(size_t(blocks));
    bound.resize(size_t(blocks));
    open_flags.resize(size_t(blocks));
    uint8_t* is_open = open_flags.data();
    float s[kRows][kLanes];
    for (int cb = 0; cb < centres_.blocks; ++cb) {
        rows_by_block_impl(centres_, cb, x, s);
        for (int r = 0; r < kRows; ++r)
            for (int j = 0; j < kLanes && cb * kLanes + j < blocks; ++j)
                centre_score[size_t(r) * blocks + size_t(cb * kLanes + j)] = s[r][j];
    }
    size_t measured = 0;
    for (int r = 0; r < rows; ++r) {
        const float* xr = x + size_t(r) * dims_;
        const float x2 = squared_length(xr, dims_);
        // Far above the rounding of a dims-long dot product; it only makes the search a little
        // less selective.
        const float margin = 1e-4f * (x2 + largest_norm2_) + 1e-30f;
        // |x - centre|^2 = score + |x|^2, taken low by the margin.
        const float* score = centre_score.data() + size_t(r) * blocks;
        Best best;
        auto measure = [&](const int* list, int n) __attribute__((always_inline)) {
            int blk[4];
            for (int i = 0; i < 4; ++i) blk[i] = list[std::min(i, n - 1)];
            float scores[4][kLanes];
            row_by_blocks_impl(words_by_block_, blk, xr, scores);
            // Most measured blocks hold nothing nearer: look at their words only if one is.
            float lowest_score = INFINITY;
            const float* flat = &scores[0][0];
#pragma omp simd reduction(min : lowest_score)
            for (int j = 0; j < 4 * kLanes; ++j) lowest_score = std::min(lowest_score, flat[j]);
            measured += size_t(n);
            if (!(lowest_score <= best.score)) return;
            for (int i = 0; i < n; ++i) {
                const uint32_t* index = words_by_block_.index.data() + size_t(blk[i]) * kLanes;
                for (int j = 0; j < kLanes; ++j) best.offer(scores[i][j], index[j]);
            }
        };
        // A block can hold a word nearer than distance t only if |x - centre| <= radius + t,
        // compared squared so there is no square root per block. The block of the nearest
        // centre gives the first t; the blocks it leaves open are measured nearest centres
        // first, each four tightening t.
        float* low = bound.data();
#pragma omp simd
        for (int blk = 0; blk < blocks; ++blk) low[blk] = std::max(0.0f, score[blk] + x2 - margin);
        float lowest = INFINITY;
#pragma omp simd reduction(min : lowest)
        for (int blk = 0; blk < blocks; ++blk) lowest = std::min(lowest, low[blk]);
        int nearest_centre = 0;
        while (nearest_centre + 1 < blocks && low[nearest_centre] != lowest) ++nearest_centre;
        measure(&nearest_centre, 1);
        float t = std::sqrt(std::max(0.0f, best.score + x2) + margin);
        int opened = 0;
        const float* radius = radius_.data();
#pragma omp simd
        for (int blk = 0; blk < blocks; ++blk) is_open[blk] = low[blk] <= (radius[blk] + t) * (radius[blk] + t);
        is_open[nearest_centre] = 0;
        for (int blk = 0; blk < blocks; ++blk) {  // without branches: most blocks are closed
            open[size_t(opened)] = blk;
            opened += is_open[blk];
        }
        std::sort(open.begin(), open.begin() + opened, [&](int a, int b) { return low[a] < low[b]; });
        int batch[4];
        int n = 0;
        for (int i = 0; i < opened; ++i) {
            const int blk = open[size_t(i)];
            const float reach = radius_[size_t(blk)] + t;
            if (!(low[blk] <= reach * reach)) continue;
            batch[n++] = blk;
            if (n == 4) {
                measure(batch, n);
                n = 0;
                t = std::sqrt(std::max(0.0f, best.score + x2) + margin);
            }
        }
        if (n > 0) measure(batch, n);
        out[r] = best.word;
    }
    return measured;
}

__attribute__((target("avx2,fma"))) size_t search_rows_avx2(const Blocks& w, const Blocks& c,
                                                            const std::vector<float>& r, float n2, int dims,
                                                            const float* x, int rows, uint32_t* out) {
    return search_rows_impl(w, c, r, n2, dims, x, rows, out);
}
size_t search_rows_baseline(const Blocks& w, const Blocks& c, const std::vector<float>& r, float n2, int dims,
                            const float* x, int rows, uint32_t* out) {
    return search_rows_impl(w, c, r, n2, dims, x, rows, out);
}

}  // namespace

size_t WordSearch::search_rows(const float* x, int rows, uint32_t* out) const {
    static const bool avx2 = kernels().rows_by_block == rows_by_block_avx2;
    return (avx2 ? search_rows_avx2 : search_rows_baseline)(words_by_block_, centres_, radius_, largest_norm2_, dims_,
                                                            x, rows, out);
}

WordSearch::WordSearch(const Vocabulary& vocabulary, bool prune)
    : dims_(vocabulary.dims), words_(vocabulary.size()), prune_(prune) {
    if (words_ == 0 || dims_ <= 0) throw std::invalid_argument("WordSearch: empty vocabulary");
    const float* c = vocabulary.centroids.data();
    std::vector<uint32_t> order(static_cast<size_t>(words_));
    std::iota(order.begin(), order.end(), 0u);
    if (prune_) order_by_bisection(c, dims_, order, 0, order.size());
    words_by_block_ = make_blocks(c, dims_, order);
    if (!prune_) return;

    const int blocks = words_by_block_.blocks;
    std::vector<float> centres(size_t(blocks) * size_t(dims_), 0.0f);
    radius_.assign(size_t(blocks), 0.0f);
    for (int blk = 0; blk < blocks; ++blk) {
        const size_t first = size_t(blk) * kLanes, last = std::min(order.size(), first + kLanes);
        std::vector<double> mean(size_t(dims_), 0.0);
        for (size_t s = first; s < last; ++s)
            for (int d = 0; d < dims_; ++d) mean[size_t(d)] += c[size_t(order[s]) * dims_ + d];
        for (int d = 0; d < dims_; ++d)
            centres[size_t(blk) * dims_ + d] = float(mean[size_t(d)] / double(last - first));
        double r2 = 0.0;
        for (size_t s = first; s < last; ++s) {
            double e = 0.0;
            for (int d = 0; d < dims_; ++d) {
                double diff = double(c[size_t(order[s]) * dims_ + d]) - double(centres[size_t(blk) * dims_ + d]);
                e += diff * diff;
            }
            r2 = std::max(r2, e);
        }
        radius_[size_t(blk)] = float(std::sqrt(r2) * (1.0 + 1e-6));
        for (size_t s = first; s < last; ++s)
            largest_norm2_ = std::max(largest_norm2_, squared_length(c + size_t(order[s]) * dims_, dims_));
    }
    std::vector<uint32_t> centre_order(static_cast<size_t>(blocks));
    std::iota(centre_order.begin(), centre_order.end(), 0u);
    centres_ = make_blocks(centres.data(), dims_, centre_order);
}

void WordSearch::nearest(std::span<const float> features, std::span<uint32_t> words) const {
    if (!prune_) return nearest_exhaustive(features, words);
    const long long count = (long long)(features.size() / size_t(dims_));
    if (words.size() < size_t(count)) throw std::invalid_argument("WordSearch::nearest: output too small");
    const long long groups = (count + kRows - 1) / kRows;
#pragma omp parallel for schedule(static) if (groups > 64)
    for (long long g = 0; g < groups; ++g) {
        const long long first = g * kRows;
        const int rows = int(std::min<long long>(kRows, count - first));
        std::vector<float> padded(size_t(kRows) * size_t(dims_), 0.0f);  // the tail's missing rows are zeros
        std::copy_n(features.data() + size_t(first) * size_t(dims_), size_t(rows) * size_t(dims_), padded.data());
        search_rows(padded.data(), rows, words.data() + first);
    }
}

void WordSearch::nearest_exhaustive(std::span<const float> features, std::span<uint32_t> words) const {
    const long long count = (long long)(features.size() / size_t(dims_));
    if (words.size() < size_t(count)) throw std::invalid_argument("WordSearch::nearest_exhaustive: output too small");
    const Kernels& k = kernels();
    const long long groups = (count + kRows - 1) / kRows;
#pragma omp parallel for schedule(static) if (groups > 8)
    for (long long g = 0; g < groups; ++g) {
        const long long first = g * kRows;
        const int rows = int(std::min<long long>(kRows, count - first));
        std::vector<float> padded(size_t(kRows) * size_t(dims_), 0.0f);
        std::copy_n(features.data() + size_t(first) * size_t(dims_), size_t(rows) * size_t(dims_), padded.data());
        Best best[kRows];
        float s[kRows][kLanes];
        for (int blk = 0; blk < words_by_block_.blocks; ++blk) {
            k.rows_by_block(words_by_block_, blk, padded.data(), s);
            const uint32_t* index = words_by_block_.index.data() + size_t(blk) * kLanes;
            for (int r = 0; r < kRows; ++r)
                for (int j = 0; j < kLanes; ++j) best[r].offer(s[r][j], index[j]);
        }
        for (int r = 0; r < rows; ++r) words[size_t(first + r)] = best[r].word;
    }
}

double WordSearch::measured_block_fraction(std::span<const float> features) const {
    const size_t count = features.size() / size_t(dims_);
    if (count == 0) return 0.0;
    if (!prune_) return 1.0;
    size_t measured = 0;
    std::vector<float> padded(size_t(kRows) * size_t(dims_));
    uint32_t out[kRows];
    for (size_t first = 0; first < count; first += kRows) {
        const int rows = int(std::min<size_t>(kRows, count - first));
        std::fill(padded.begin(), padded.end(), 0.0f);
        std::copy_n(features.data() + first * size_t(dims_), size_t(rows) * size_t(dims_), padded.data());
        measured += search_rows(padded.data(), rows, out);
    }
    return double(measured) / (double(count) * double(words_by_block_.blocks));
}

}  // namespace s2d::index
