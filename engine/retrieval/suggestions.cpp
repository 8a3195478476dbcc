#include "engine/retrieval/suggestions.h"

#include <algorithm>
#include <limits>
#include <set>

#include "engine/index/vocabulary.h"

namespace s2d::retrieval {

std::vector<PartRef> suggest_adjacent_parts(const RetrievalIndex& index, const std::vector<Candidate>& results,
                                            const std::vector<std::string>& exclude_labels,
                                            const SuggestionParams& params) {
    const database::Database& db = index.db();
    std::set<std::string> excluded(exclude_labels.begin(), exclude_labels.end());
    std::vector<PartRef> pool;
    std::set<uint32_t> seen;
    for (size_t i = 0; i < results.size() && i < params.top_k; ++i) {
        const PartRef& r = results[i].part;
        const database::Model& m = db.models[r.model];
        excluded.insert(m.parts[r.part].label);  // never suggest another of the placed part's kind
        for (int n : m.neighbours(int(r.part))) {
            PartRef q{r.model, uint32_t(n)};
            if (seen.insert(index.id_of(q)).second) pool.push_back(q);
        }
    }
    // Nothing the design has already, nor what stands in for it (a seat once a table top
    // serves as the seat).
    auto in_design = [&](const std::string& label) {
        return std::any_of(excluded.begin(), excluded.end(),
                           [&](const std::string& e) { return database::labels_compatible(e, label); });
    };
    pool.erase(std::remove_if(pool.begin(), pool.end(),
                              [&](const PartRef& p) { return in_design(db.models[p.model].parts[p.part].label); }),
               pool.end());
    if (pool.size() <= size_t(params.count)) return pool;

    // Cluster the pool's D2 distributions; suggest the member nearest each centre.
    const int dims = int(db.models[pool[0].model].parts[pool[0].part].d2.size());
    std::vector<float> x;
    for (const PartRef& p : pool) {
        const std::vector<float>& d2 = db.models[p.model].parts[p.part].d2;
        if (int(d2.size()) != dims) throw std::runtime_error("parts differ in their D2 length");
        x.insert(x.end(), d2.begin(), d2.end());
    }
    index::Vocabulary centres =
        index::train_vocabulary(x, dims, {.words = params.count, .max_iterations = 20, .seed = params.seed});
    std::vector<PartRef> out;
    std::set<uint32_t> chosen;
    for (int c = 0; c < centres.size(); ++c) {
        float best = std::numeric_limits<float>::infinity();
        size_t best_i = 0;
        for (size_t i = 0; i < pool.size(); ++i) {
            if (chosen.count(uint32_t(i))) continue;
            float d = 0.0f;
            for (int k = 0; k < dims; ++k)
                d += (x[i * size_t(dims) + size_t(k)] - centres.centroids[size_t(c) * size_t(dims) + size_t(k)]) *
                     (x[i * size_t(dims) + size_t(k)] - centres.centroids[size_t(c) * size_t(dims) + size_t(k)]);
            if (d < best) {
                best = d;
                best_i = i;
            }
        }
        if (best < std::numeric_limits<float>::infinity() && chosen.insert(uint32_t(best_i)).second)
            out.push_back(pool[best_i]);
    }
    return out;
}

}  // namespace s2d::retrieval
