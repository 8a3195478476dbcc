#include "engine/index/tfidf.h"

#include <algorithm>
#include <cmath>
#include <map>

namespace s2d::index {

void WordStatistics::add_image(std::span<const uint16_t> words) {
    for (uint16_t w : words) {
        if (w >= occurrences.size()) occurrences.resize(size_t(w) + 1, 0.0);
        occurrences[w] += 1.0;
    }
    total += double(words.size());
}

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

namespace {

// Counts runs of equal words in a sorted list (cheaper than a map for the ~100 words of a drawing).
SparseHistogram histogram_of_sorted(const std::vector<uint32_t>& sorted, const WordStatistics& stats) {
    SparseHistogram h;
    if (sorted.empty()) return h;
    const double total = double(sorted.size());
    double norm2 = 0.0;
    for (size_t i = 0; i < sorted.size();) {
        size_t j = i;
        while (j < sorted.size() && sorted[j] == sorted[i]) ++j;
        double weight = (double(j - i) / total) * stats.idf(sorted[i]);
        if (weight != 0.0) {
            h.words.push_back(sorted[i]);
            h.weights.push_back(float(weight));
            norm2 += double(float(weight)) * double(float(weight));
        }
        i = j;
    }
    h.norm = std::sqrt(norm2);
    return h;
}

}  // namespace

SparseHistogram tfidf_histogram(std::span<const uint32_t> image_words, const WordStatistics& stats) {
    std::vector<uint32_t> sorted(image_words.begin(), image_words.end());
    std::sort(sorted.begin(), sorted.end());
    return histogram_of_sorted(sorted, stats);
}

SparseHistogram tfidf_histogram(std::span<const uint16_t> image_words, const WordStatistics& stats) {
    std::vector<uint32_t> sorted(image_words.begin(), image_words.end());
    std::sort(sorted.begin(), sorted.end());
    return histogram_of_sorted(sorted, stats);
}

HistogramBuilder::HistogramBuilder(const WordStatistics& stats) {
    idf_.resize(stats.occurrences.size());
    for (size_t w = 0; w < idf_.size(); ++w) idf_[w] = stats.idf(uint32_t(w));
    counts_.assign(idf_.size(), 0);
}

SparseHistogram HistogramBuilder::operator()(std::span<const uint16_t> image_words) {
    SparseHistogram h;
    if (image_words.empty()) return h;
    touched_.clear();
    for (uint16_t w : image_words) {
        if (w >= counts_.size()) continue;  // never seen in training: IDF 0, no weight
        if (counts_[w]++ == 0) touched_.push_back(w);
    }
    // Words in ascending order: sorted when few, read off the table in order when many.
    if (touched_.size() * 16 < counts_.size()) {
        std::sort(touched_.begin(), touched_.end());
    } else {
        touched_.clear();
        for (uint32_t w = 0; w < counts_.size(); ++w)
            if (counts_[w]) touched_.push_back(w);
    }
    const double total = double(image_words.size());
    double norm2 = 0.0;
    for (uint32_t w : touched_) {
        double weight = (double(counts_[w]) / total) * idf_[w];
        counts_[w] = 0;
        if (weight == 0.0) continue;
        h.words.push_back(w);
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
        if (a.words[i] < b.words[j])
            ++i;
        else if (a.words[i] > b.words[j])
            ++j;
        else {
            dot += double(a.weights[i]) * double(b.weights[j]);
            ++i;
            ++j;
        }
    }
    return dot / (a.norm * b.norm);
}

}  // namespace s2d::index
