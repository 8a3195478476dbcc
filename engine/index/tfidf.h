#pragma once
// Bag-of-words histograms weighted by term frequency - inverse document frequency, exactly as
// the paper writes it: h_i := (h_i / sum_j h_j) * log(N / N_i), where N_i is the number of
// occurrences of word i and N the total number of words in the whole training image set; and
// their similarity s(h_i, h_j) = <h_i, h_j> / (|h_i| |h_j|) (the paper's Eq. 2).
#include <cstdint>
#include <span>
#include <vector>

namespace s2d::index {

// Word occurrence counts over a training set of images.
struct WordStatistics {
    std::vector<double> occurrences;  // N_i, one per word
    double total = 0.0;               // N
    void add_image(std::span<const uint32_t> words);
    void add_image(std::span<const uint16_t> words);  // the stored form of a database's words
    // log(N / N_i); 0 for a word never seen in training (it tells nothing about an image).
    double idf(uint32_t word) const;
};

// A sparse TF-IDF histogram: words ascending, each with its weight, and the L2 norm.
struct SparseHistogram {
    std::vector<uint32_t> words;
    std::vector<float> weights;
    double norm = 0.0;
    bool empty() const { return words.empty(); }
};

SparseHistogram tfidf_histogram(std::span<const uint32_t> image_words, const WordStatistics& stats);
SparseHistogram tfidf_histogram(std::span<const uint16_t> image_words, const WordStatistics& stats);

// The same histograms, many at a time: the IDF of every word computed once, and the words of
// a drawing counted in a dense table instead of sorted. One per thread.
class HistogramBuilder {
public:
    explicit HistogramBuilder(const WordStatistics& stats);
    SparseHistogram operator()(std::span<const uint16_t> image_words);

private:
    std::vector<double> idf_;
    std::vector<uint32_t> counts_;
    std::vector<uint32_t> touched_;
};

// Cosine similarity; 0 when either histogram is empty or zero.
double cosine_similarity(const SparseHistogram& a, const SparseHistogram& b);

}  // namespace s2d::index
