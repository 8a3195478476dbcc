#include "engine/index/term_index.h"

#include <algorithm>
#include <iterator>

namespace s2d::index {

SparseHistogram TermIndex::histogram(std::span<const float> features) const {
    if (features.empty()) return {};
    return tfidf_histogram(assign_words(vocabulary, features), statistics);
}

std::vector<uint32_t> intersect_sorted(const std::vector<std::vector<uint32_t>>& sets) {
    if (sets.empty()) return {};
    std::vector<uint32_t> result = sets[0];
    for (size_t i = 1; i < sets.size() && !result.empty(); ++i) {
        std::vector<uint32_t> next;
        std::set_intersection(result.begin(), result.end(), sets[i].begin(), sets[i].end(), std::back_inserter(next));
        result = std::move(next);
    }
    return result;
}

}  // namespace s2d::index
