#include "engine/index/tfidf.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace s2d::index {

void WordStatistics::add_image(std::span<const uint32_t> words) {
    for (uint32_t w : words) {
        if (w >= occurrences.size()) occurrences.resize(size_t(w) + 1, 0.0);
        occurrences[w] += 1.0;
    }
    total += double(words.size());
}

double WordStatistics::idf(uint32_t word) const {
    if (word >= occurrences.size() || occurrences[word] <= 0.0) return 0.0;
    return std::log(total / occurrences[word]);
}

SparseHistogram tfidf_histogram(std::span<const uint32_t> image_words, const WordStatistics& stats) {
    SparseHistogram h;
    if (image_words.empty()) return h;
    std::map<uint32_t, int> counts;
    for (uint32_t w : image_words) ++counts[w];
    const double total = double(image_words.size());
    double norm2 = 0.0;
    for (auto [word, count] : counts) {
        double weight = (double(count) / total) * stats.idf(word);
        if (weight == 0.0) continue;
        h.words.push_back(word);
        h.weights.push_back(float(weight));
        norm2 += double(float(weight)) * double(float(weight));
    }
    h.norm = std::sqrt(norm2);
    return h;
}

double cosine_similarity(const SparseHistogram& a, const SparseHistogram& b) {
    if (a.norm <= 0.0 || b.norm <= 0.0) return 0.0;
    // Merge in word order; the inverted index adds the same products in the same order, so the
    // two give identical scores.
    double dot = 0.0;
    size_t i = 0, j = 0;
    while (i < a.words.size() && j < b.words.size()) {
        if (a.words[i] < b.words[j]) ++i;
        else if (a.words[i] > b.words[j]) ++j;
        else {
            dot += double(a.weights[i]) * double(b.weights[j]);
            ++i;
            ++j;
        }
    }
    return dot / (a.norm * b.norm);
}

}  // namespace s2d::index
