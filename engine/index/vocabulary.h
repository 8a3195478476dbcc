#pragma once
// Visual vocabularies (paper: "we build a visual vocabulary by clustering the features, where
// each cluster centroid is a visual word ... 2500"): k-means with k-means++ seeding
// (Arthur & Vassilvitskii 2007), deterministic from a seed, and the assignment of features to
// their nearest word.
#include <cstdint>
#include <span>
#include <stop_token>
#include <vector>

namespace s2d::index {

struct Vocabulary {
    int dims = 64;
    std::vector<float> centroids;  // size() by dims
    int size() const { return dims ? int(centroids.size() / size_t(dims)) : 0; }
    std::span<const float> word(int i) const { return {centroids.data() + size_t(i) * dims, size_t(dims)}; }
};

struct KMeansParams {
    int words = 2500;
    int max_iterations = 30;
    uint64_t seed = 1;
    double tolerance = 1e-4;  // stop when inertia falls by less than this fraction
    // Looked at every few seeds and every iteration (a default vocabulary takes ~20 s):
    // training then throws s2d::Stopped (engine/io/stopped.h).
    std::stop_token stop;
};

struct KMeansReport {
    std::vector<double> inertia;  // sum of squared distances after each iteration
    int reseeded = 0;             // empty clusters moved to the worst-served feature
};

// Clusters `features` (count by dims). Throws std::invalid_argument when there are fewer
// features than words.
Vocabulary train_vocabulary(std::span<const float> features, int dims, const KMeansParams& params,
                            KMeansReport* report = nullptr);

// The nearest word (squared Euclidean distance, lowest index on ties) of each feature,
// computed as |c|^2 - 2 x.c by WordSearch (word_search.h; build one and keep it when searching
// repeatedly, this builds one per call); where two words are equally near within
// float rounding it may pick either (nearest_word_reference() is the plain definition).
void assign_words(const Vocabulary& vocabulary, std::span<const float> features, std::span<uint32_t> words);
std::vector<uint32_t> assign_words(const Vocabulary& vocabulary, std::span<const float> features);
// Whether assign_words runs its AVX2+FMA kernel on this CPU (fused multiply-adds; the GPU
// kernel reproduces exactly that arithmetic), rather than the baseline one.
bool assign_words_uses_fma();

// One feature's nearest word by direct differences, and its squared distance.
uint32_t nearest_word_reference(const Vocabulary& vocabulary, std::span<const float> feature,
                                float* distance = nullptr);

}  // namespace s2d::index
