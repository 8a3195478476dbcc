#include "engine/retrieval/whole_object.h"

#include <algorithm>

#include "engine/contours/view_sphere.h"

namespace s2d::retrieval {

WholeObjectIndex::WholeObjectIndex(const RetrievalIndex& index) : index_(&index), encoder_(index) {}

const std::vector<index::SparseHistogram>& WholeObjectIndex::view_histograms(int view) const {
    auto it = by_view_.find(view);
    if (it != by_view_.end()) return it->second;
    const database::Database& db = index_->db();
    contours::ViewSphere sphere(index_->views());
    std::vector<index::SparseHistogram> out(db.models.size());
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
            out[size_t(i)] = encoder.encode_normalized(drawing);
        }
    }
    return by_view_.emplace(view, std::move(out)).first->second;
}

std::vector<ModelMatch> WholeObjectIndex::rank(database::ObjectClass c, const index::SparseHistogram& sketch, int view, size_t top) const {
    if (view < 0 || view >= index_->views())
        throw std::invalid_argument("view " + std::to_string(view) + " is outside the database's " + std::to_string(index_->views()) + " views");
    const std::vector<index::SparseHistogram>& h = view_histograms(view);
    const database::Database& db = index_->db();
    std::vector<ModelMatch> out;
    for (uint32_t m = 0; m < db.models.size(); ++m)
        if (database::class_group(db.models[m].object_class) == database::class_group(c))
            out.push_back({m, index::cosine_similarity(sketch, h[m])});
    std::sort(out.begin(), out.end(), [](const ModelMatch& a, const ModelMatch& b) { return a.score != b.score ? a.score > b.score : a.model < b.model; });
    if (out.size() > top) out.resize(top);
    return out;
}

}  // namespace s2d::retrieval
