#pragma once
// Exact nearest-word search: the word assignment of the build, of k-means and of every sketch.
//
// A drawing's features sit close to their words (mean distance 0.165 on unit-length GALF
// descriptors of the default database, while a block of 16 neighbouring words has a mean
// radius of 0.58), so most words can be ruled out without
// being measured. The words are grouped sixteen to a block by recursive bisection along the
// principal axis (tight groups); each block keeps its centre and radius, and by the triangle
// inequality a block whose centre lies farther from the feature than its radius plus the best
// distance found so far cannot hold the nearest word. The blocks that may hold it are measured
// with the exhaustive kernel's own arithmetic (|c|^2 - 2 x.c, the same fused multiply-adds in
// the same order), and ties go to the lower word index, so the answer is the exhaustive
// search's word for word (tests/index_test); the bounds carry a margin far above float
// rounding, so pruning never depends on it.
#include <cstdint>
#include <span>
#include <vector>

#include "engine/index/vocabulary.h"

namespace s2d::index {

class WordSearch {
public:
    // prune = false lays the words out for nearest_exhaustive() alone (nearest() then measures
    // every word too), skipping the grouping: for one-off searches of a few features.
    explicit WordSearch(const Vocabulary& vocabulary, bool prune = true);

    // The nearest word of each feature (count by dims), lowest index on ties.
    void nearest(std::span<const float> features, std::span<uint32_t> words) const;
    // The same by measuring every word: the reference the pruning is tested and timed against.
    void nearest_exhaustive(std::span<const float> features, std::span<uint32_t> words) const;

    int dims() const { return dims_; }
    int size() const { return words_; }
    int blocks() const { return words_by_block_.blocks; }
    int centre_blocks() const { return centres_.blocks; }  // measured for every four features
    // How many of the vocabulary's blocks a search of `features` measures, on average (for
    // `s2d bench` and the tests: the fraction of the exhaustive work that is left).
    double measured_block_fraction(std::span<const float> features) const;

    // The words' storage, shared with the kernels: blocks of kLanes words, dimension-major
    // inside a block, so one feature value multiplies kLanes words at once.
    static constexpr int kLanes = 16;
    struct Blocks {
        int dims = 0, count = 0, blocks = 0;
        std::vector<float> values;    // blocks by dims by kLanes
        std::vector<float> norms;     // blocks * kLanes: |c|^2, +inf in padding lanes
        std::vector<uint32_t> index;  // blocks * kLanes: the word each lane holds
    };

private:
    int dims_ = 0, words_ = 0;
    bool prune_ = true;
    Blocks words_by_block_;       // the words, grouped into tight blocks
    Blocks centres_;              // one "word" per block: its centre
    std::vector<float> radius_;   // per block: farthest word from the centre, rounded up
    float largest_norm2_ = 0.0f;  // the largest |c|^2, for the rounding margin

    size_t search_rows(const float* x, int rows, uint32_t* out) const;  // returns blocks measured
};

}  // namespace s2d::index
