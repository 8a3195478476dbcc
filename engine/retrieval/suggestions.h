#pragma once
// Suggesting adjacent parts (paper, "Suggesting adjacent parts"): once a part is placed, the
// parts adjacent to the top K results for it, in their own models, are candidates for what to
// add next; k-means on their D2 shape distributions removes the redundancy, and the part
// nearest each cluster centre is suggested.
#include <vector>

#include "engine/retrieval/retrieval.h"

namespace s2d::retrieval {

struct SuggestionParams {
    size_t top_k = 10;  // results of the placed part's retrieval whose neighbours are gathered
    int count = 5;      // suggestions wanted (clusters)
    uint64_t seed = 1;
};

// `results`: the ranked candidates the placed part was chosen from. Returns at most `count`
// distinct parts, none of the placed part's own label, each adjacent (in its model) to one of
// the top K results; `exclude_labels` (labels already in the design) are skipped too, with
// the labels compatible with them (no seat once a table top serves as the seat).
std::vector<PartRef> suggest_adjacent_parts(const RetrievalIndex& index, const std::vector<Candidate>& results,
                                            const std::vector<std::string>& exclude_labels,
                                            const SuggestionParams& params = {});

}  // namespace s2d::retrieval
