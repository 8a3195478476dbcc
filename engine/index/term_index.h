#pragma once
// The paper keeps three visual vocabularies V_k and inverted indexes Ind_k, one for each term
// of Eq. 1 (section "Part retrieval"): k = sketch (full view images, matched against the
// user's sketch), detail (centre-window images, s_detail), style (common-view images, the
// overall-shape term). A query's search space is E = A_1 ∩ A_2 ∩ A_3, the candidates that
// share words with the query in all three. What an image id means (a part's view) is the
// retrieval stage's business; here each term is a vocabulary, its statistics and its index.
#include <array>
#include <cstdint>
#include <vector>

#include "engine/index/inverted_index.h"
#include "engine/index/tfidf.h"
#include "engine/index/vocabulary.h"

namespace s2d::index {

enum class Term : int { Sketch = 0, Detail = 1, Style = 2 };
inline constexpr int kTermCount = 3;

struct TermIndex {
    Vocabulary vocabulary;
    WordStatistics statistics;
    InvertedIndex index;

    // Words of `features` (count by dims) -> TF-IDF histogram in this term's vocabulary.
    SparseHistogram histogram(std::span<const float> features) const;
};

using TermIndexes = std::array<TermIndex, kTermCount>;

// The intersection of ascending id lists (E = ∩ A_k); empty input gives an empty set.
std::vector<uint32_t> intersect_sorted(const std::vector<std::vector<uint32_t>>& sets);

}  // namespace s2d::index
