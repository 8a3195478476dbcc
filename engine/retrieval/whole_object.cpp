#include "engine/retrieval/whole_object.h"

#include <algorithm>
#include <functional>

#include "engine/contours/view_sphere.h"
#include "engine/retrieval/whole_object_cache.h"

namespace s2d::retrieval {

WholeObjectIndex::WholeObjectIndex(const RetrievalIndex& index, std::filesystem::path cache_dir)
    : index_(&index), cache_dir_(std::move(cache_dir)), encoder_(index) {}

std::vector<features::Words> WholeObjectIndex::draw_words(int view) const {
    const database::Database& db = index_->db();
    contours::ViewSphere sphere(index_->views());
    std::vector<features::Words> out(db.models.size());
    // Drawings in parallel; the encoder's Gabor bank is read-only, so each thread gets its own.
#pragma omp parallel
    {
        SketchEncoder encoder(*index_);
#pragma omp for schedule(dynamic, 1)
        for (long long i = 0; i < (long long)db.models.size(); ++i) {
            geometry::Mesh whole;
            for (const database::Part& p : db.models[size_t(i)].parts) geometry::append(whole, p.mesh);
            if (whole.faces.empty()) continue;
            features::LineImage drawing = encoder.describer().draw(whole, {sphere[view]}).front();
            if (drawing.empty_of_lines()) continue;
            out[size_t(i)] = encoder.words_of_normalized(drawing);
        }
    }
    return out;
}

const std::vector<index::SparseHistogram>& WholeObjectIndex::view_histograms(int view) const {
    auto it = by_view_.find(view);
    if (it != by_view_.end()) return it->second;
    const size_t models = index_->db().models.size();
    std::vector<features::Words> words;
    if (cache_dir_.empty()) {
        words = draw_words(view);
    } else {
        if (identity_ == 0) identity_ = whole_object_identity(*index_);  // hashes every mesh: once
        const uint64_t identity = identity_;
        std::filesystem::path file = whole_object_cache_file(cache_dir_, identity, view);
        CachedWords cached = read_whole_object_words(file, identity, view, models);
        if (cached.words) {
            words = std::move(*cached.words);
            ++views_from_cache_;
        } else {
            if (!cached.problem.empty()) cache_problems_.push_back(cached.problem + "; drawn again");
            words = draw_words(view);
            try {
                write_whole_object_words(file, identity, view, words);
            } catch (const std::exception& e) {
                cache_problems_.push_back(std::string(e.what()) + " (the drawings are used but not kept)");
            }
        }
    }
    // An empty drawing keeps an empty histogram, as before the cache.
    std::vector<index::SparseHistogram> out(models);
    for (size_t m = 0; m < models; ++m)
        if (!words[m].empty()) out[m] = index_->histogram(index::Term::Sketch, words[m]);
    return by_view_.emplace(view, std::move(out)).first->second;
}

const std::vector<double>& WholeObjectIndex::hubness(int view) const {
    auto it = hubness_.find(view);
    if (it != hubness_.end()) return it->second;
    const std::vector<index::SparseHistogram>& h = view_histograms(view);
    const database::Database& db = index_->db();
    std::vector<double> out(db.models.size(), 0.0);
#pragma omp parallel for schedule(dynamic, 4)
    for (long long i = 0; i < (long long)db.models.size(); ++i) {
        const uint32_t m = uint32_t(i);
        std::vector<double> cosines;
        for (uint32_t o = 0; o < db.models.size(); ++o)
            if (o != m &&
                database::class_group(db.models[o].object_class) == database::class_group(db.models[m].object_class))
                cosines.push_back(index::cosine_similarity(h[m], h[o]));
        const size_t k = std::min(cosines.size(), size_t(kHubNeighbours));
        std::partial_sort(cosines.begin(), cosines.begin() + std::ptrdiff_t(k), cosines.end(), std::greater<>());
        double sum = 0.0;
        for (size_t j = 0; j < k; ++j) sum += cosines[j];
        out[m] = k ? sum / double(k) : 0.0;
    }
    return hubness_.emplace(view, std::move(out)).first->second;
}

std::vector<ModelMatch> WholeObjectIndex::rank(database::ObjectClass c, const index::SparseHistogram& sketch, int view,
                                               size_t top) const {
    if (view < 0 || view >= index_->views())
        throw std::invalid_argument("view " + std::to_string(view) + " is outside the database's " +
                                    std::to_string(index_->views()) + " views");
    const std::vector<index::SparseHistogram>& h = view_histograms(view);
    const std::vector<double>* hubs = hub_weight != 0.0 ? &hubness(view) : nullptr;
    const database::Database& db = index_->db();
    std::vector<ModelMatch> out;
    for (uint32_t m = 0; m < db.models.size(); ++m)
        if (database::class_group(db.models[m].object_class) == database::class_group(c))
            out.push_back({m, index::cosine_similarity(sketch, h[m]) - (hubs ? hub_weight * (*hubs)[m] : 0.0)});
    std::sort(out.begin(), out.end(), [](const ModelMatch& a, const ModelMatch& b) {
        return a.score != b.score ? a.score > b.score : a.model < b.model;
    });
    if (out.size() > top) out.resize(top);
    return out;
}

}  // namespace s2d::retrieval
