#pragma once
// Whole-object sketches: people sometimes draw the whole object rather than one part. Such a
// sketch ranks the models of the class group by the same sketch-term similarity, against each
// model's whole contour drawing from the precomputed view nearest the user's. The database
// stores drawings of parts only, so a view's whole-model drawings are made (contours of all
// parts together, thinned, GALF, words, TF-IDF in the sketch term's statistics) the first time
// that view is asked for, and kept: in memory, and with a cache folder on disk
// (whole_object_cache.h), so the next process reads the words instead of drawing them again.
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/retrieval/retrieval.h"
#include "engine/retrieval/sketch_encoder.h"

namespace s2d::retrieval {

struct ModelMatch {
    uint32_t model = 0;
    double score = 0.0;  // s(c_user, c(M)), the sketch term's cosine, less hub_weight * hubness
};

class WholeObjectIndex {
public:
    // `cache_dir` empty: nothing on disk.
    explicit WholeObjectIndex(const RetrievalIndex& index, std::filesystem::path cache_dir = {});
    // Models of `c`'s class group, best first (ties by model index), at most `top`.
    std::vector<ModelMatch> rank(database::ObjectClass c, const index::SparseHistogram& sketch, int view,
                                 size_t top) const;
    // The whole-model histograms of one view (built on first use).
    const std::vector<index::SparseHistogram>& view_histograms(int view) const;
    // How much of a hub each model's drawing is in one view: the mean of its kHubNeighbours best
    // cosines with the other models of its class group (built on first use). A drawing whose
    // words are common in everything (a table's few long lines) is near to any sketch and
    // would top every list; rank() takes hub_weight times this off its cosine (the
    // cross-domain similarity local scaling of Conneau et al. 2018, on the database side
    // only, as the sketch's own term does not change its ranking). The weight was chosen on
    // the shared Quick, Draw! sample (docs/evaluation-results.md); 0 is the plain cosine.
    static constexpr int kHubNeighbours = 10;
    const std::vector<double>& hubness(int view) const;
    double hub_weight = 0.5;
    // Views whose words came from the cache folder, and the problems met with it (a damaged
    // file drawn again, a folder that cannot be written), for the caller to report.
    int views_from_cache() const { return views_from_cache_; }
    const std::vector<std::string>& cache_problems() const { return cache_problems_; }

private:
    std::vector<features::Words> draw_words(int view) const;

    const RetrievalIndex* index_;
    std::filesystem::path cache_dir_;
    mutable uint64_t identity_ = 0;  // whole_object_identity, hashed once on first use of the cache
    mutable int views_from_cache_ = 0;
    mutable std::vector<std::string> cache_problems_;
    SketchEncoder encoder_;
    mutable std::map<int, std::vector<index::SparseHistogram>> by_view_;
    mutable std::map<int, std::vector<double>> hubness_;
};

}  // namespace s2d::retrieval
