#pragma once
// Inverted index from visual word to the images that contain it (paper: "we employ the
// inverted index structure to reduce the search space"). A query touches only the postings of
// its own words; its scores equal cosine_similarity() exactly, and its ranking equals a
// brute-force scan of every image.
#include <cstdint>
#include <vector>

#include "engine/index/tfidf.h"

namespace s2d::index {

struct Match {
    uint32_t image = 0;
    double score = 0.0;
};

class InvertedIndex {
public:
    // Adds image `id` (ids need not be dense, but each is added once).
    void add(uint32_t id, const SparseHistogram& histogram);
    size_t images() const { return histograms_.size(); }

    // The `top` best images by cosine similarity, best first (ties: lower id first); images
    // sharing no word with the query never appear.
    std::vector<Match> query(const SparseHistogram& q, size_t top) const;
    // Every image sharing at least one word with `q` (ascending ids): the candidate set A_k.
    std::vector<uint32_t> candidates(const SparseHistogram& q) const;
    // The cosine similarity of `q` with every image at once, by image id (`out` is resized to one
    // past the largest id added; ids never added and images sharing no word get 0). Each value
    // equals score(q, id) bit for bit; the cost is the postings of q's words, not the images.
    void similarities(const SparseHistogram& q, std::vector<double>& out) const;
    // The same ranking by scoring every image (for tests and benchmarks).
    std::vector<Match> brute_force(const SparseHistogram& q, size_t top) const;
    // Cosine similarity of `q` with one indexed image.
    double score(const SparseHistogram& q, uint32_t id) const;

private:
    struct Posting {
        uint32_t slot;  // index into histograms_
        float weight;
    };
    std::vector<std::vector<Posting>> postings_;  // by word
    std::vector<uint32_t> ids_;                   // by slot
    std::vector<SparseHistogram> histograms_;     // by slot
    std::vector<uint32_t> slot_of_;               // by id, UINT32_MAX when absent
    bool ids_are_slots_ = true;                   // every id added so far equals its slot
};

// Sorts best first with ties broken by id, and keeps `top`.
void rank(std::vector<Match>& matches, size_t top);

}  // namespace s2d::index
