#include "engine/retrieval/retrieval.h"

#include <algorithm>
#include <array>
#include <set>
#include <stdexcept>
#include <unordered_map>

#include "engine/contours/view_sphere.h"

namespace s2d::retrieval {
namespace {

index::SparseHistogram to_histogram(const std::vector<uint16_t>& words, const index::WordStatistics& stats) {
    return index::tfidf_histogram(std::span<const uint16_t>(words), stats);
}

// Mean over the two common-view orientations of the cosine of matching orientations.
double common_view_similarity(const index::SparseHistogram* a, const index::SparseHistogram* b) {
    return 0.5 * (index::cosine_similarity(a[0], b[0]) + index::cosine_similarity(a[1], b[1]));
}

// theta_M(p'): the part of model m labelled like `label`, or -1.
int part_labelled(const database::Model& m, const std::string& label) {
    for (size_t i = 0; i < m.parts.size(); ++i)
        if (m.parts[i].label == label) return int(i);
    return -1;
}

void check(const RetrievalIndex& ix, const Query& q) {
    const auto& labels = database::class_labels(q.object_class);
    bool known = std::find(labels.begin(), labels.end(), q.label) != labels.end();
    if (!known)
        throw std::invalid_argument("'" + q.label + "' is no " + std::string(database::class_name(q.object_class)) +
                                    " label");
    if (q.view < 0 || q.view >= ix.views())
        throw std::invalid_argument("view " + std::to_string(q.view) + " is outside the database's " +
                                    std::to_string(ix.views()) + " views");
    if (q.nearby_views < 1 || q.nearby_views > RetrievalIndex::kMaxNearbyViews)
        throw std::invalid_argument("nearby views " + std::to_string(q.nearby_views) + ": between 1 and " +
                                    std::to_string(RetrievalIndex::kMaxNearbyViews));
    for (const PartRef& p : q.placed) {
        const std::string name = "placed part " + std::to_string(p.model) + ":" + std::to_string(p.part);
        if (p.model >= ix.db().models.size() || p.part >= ix.db().models[p.model].parts.size())
            throw std::invalid_argument(name + " does not exist");
        if (!ix.described(ix.id_of(p)))
            throw std::invalid_argument(name + " has no words yet (its class is still building)");
    }
}

// The views the sketch term searches: the query's nearby views, as many as asked for and the
// database has.
std::span<const int> searched_views(const RetrievalIndex& ix, const Query& q) {
    const std::span<const int> near = ix.nearby_views(q.view);
    return near.first(std::min(near.size(), size_t(q.nearby_views)));
}

// The sketch term: the best cosine of the sketch with the part's drawings in the query's
// nearby views.
double sketch_term(const RetrievalIndex& ix, const Query& q, uint32_t id) {
    double best = 0.0;
    for (int view : searched_views(ix, q))
        best = std::max(best, index::cosine_similarity(q.sketch, ix.sketch(id, view)));
    return best;
}

bool is_candidate(const RetrievalIndex& ix, const Query& q, uint32_t id) {
    const PartRef& r = ix.part(id);
    const database::Model& m = ix.db().models[r.model];
    return ix.described(id) && database::class_group(m.object_class) == database::class_group(q.object_class) &&
           database::labels_compatible(q.label, m.parts[r.part].label);
}

void rank(std::vector<Candidate>& c, const RetrievalIndex& ix, size_t top) {
    auto better = [&](const Candidate& a, const Candidate& b) {
        return a.score != b.score ? a.score > b.score : ix.id_of(a.part) < ix.id_of(b.part);
    };
    // A total order (ties by id), so the first `top` are the same whichever sort finds them.
    if (c.size() > top) {
        std::partial_sort(c.begin(), c.begin() + std::ptrdiff_t(top), c.end(), better);
        c.resize(top);
    } else {
        std::sort(c.begin(), c.end(), better);
    }
}

}  // namespace

RetrievalIndex::RetrievalIndex(const database::Database& db) : db_(&db) {
    if (!db.views) throw std::invalid_argument("the database has no views (build it with --views)");
    const database::ViewData& v = *db.views;
    views_ = v.params.views;
    {
        const contours::ViewSphere sphere(views_);
        const int k = std::min(kMaxNearbyViews, views_);
        for (int view = 0; view < views_; ++view) {
            std::vector<std::pair<float, int>> by_angle;
            for (int other = 0; other < views_; ++other)
                by_angle.push_back({-glm::dot(sphere[view].toward_camera, sphere[other].toward_camera), other});
            // Itself first whatever the rounding; ties by index.
            by_angle[size_t(view)].first = -2.0f;
            std::sort(by_angle.begin(), by_angle.end());
            for (int i = 0; i < k; ++i) nearby_.push_back(by_angle[size_t(i)].second);
        }
    }
    std::unordered_map<std::string, uint16_t> numbers;
    auto number = [&](const std::string& label) {
        auto [it, added] = numbers.try_emplace(label, uint16_t(label_names_.size()));
        if (added) {
            if (label_names_.size() == UINT16_MAX)
                throw std::invalid_argument("the database has over 65,535 different part labels");
            label_names_.push_back(label);
        }
        return it->second;
    };
    neighbour_begin_.push_back(0);
    for (uint32_t m = 0; m < db.models.size(); ++m) {
        const database::Model& model = db.models[m];
        first_part_.push_back(uint32_t(parts_.size()));
        for (uint32_t p = 0; p < model.parts.size(); ++p) {
            parts_.push_back({m, p});
            described_.push_back(database::has_words(v, m, p));
            label_.push_back(number(model.parts[p].label));
            group_.push_back(uint8_t(database::class_group(model.object_class)));
            std::vector<uint16_t> adjacent;
            for (int n : model.neighbours(int(p))) adjacent.push_back(number(model.parts[size_t(n)].label));
            std::sort(adjacent.begin(), adjacent.end());
            adjacent.erase(std::unique(adjacent.begin(), adjacent.end()), adjacent.end());
            neighbour_labels_.insert(neighbour_labels_.end(), adjacent.begin(), adjacent.end());
            neighbour_begin_.push_back(uint32_t(neighbour_labels_.size()));
        }
    }
    first_part_.push_back(uint32_t(parts_.size()));  // one past the last model's parts
    // Word statistics of each term over its whole training set: every drawing of the database.
    // (A database still building: every drawing of its finished class groups.)
    for (uint32_t id = 0; id < parts_.size(); ++id)
        if (described_[id]) {
            const database::PartWords& w = v.words[parts_[id].model][parts_[id].part];
            for (const auto& s : w.sketch) stats_[0].add_image(std::span<const uint16_t>(s));
            for (const auto& s : w.detail) stats_[1].add_image(std::span<const uint16_t>(s));
            for (const auto& s : w.style) stats_[2].add_image(std::span<const uint16_t>(s));
        }
    // The histograms in parallel (a default database has 200 000), then one inverted index per
    // view in parallel; the indexes add parts in id order, as a sequential build would.
    const size_t n = parts_.size();
    sketch_.resize(n * size_t(views_));
    detail_.resize(n * 2);
    style_.resize(n * 2);
#pragma omp parallel
    {
        index::HistogramBuilder sketch(stats_[0]), detail(stats_[1]), style(stats_[2]);
#pragma omp for schedule(dynamic, 4)
        for (long long i = 0; i < (long long)n; ++i) {
            size_t id = size_t(i);
            if (!described_[id]) continue;  // empty histograms: in no index, matching nothing
            const database::PartWords& w = v.words[parts_[id].model][parts_[id].part];
            for (int view = 0; view < views_; ++view)
                sketch_[id * size_t(views_) + size_t(view)] = sketch(w.sketch[size_t(view)]);
            for (int o = 0; o < 2; ++o) {
                detail_[id * 2 + size_t(o)] = detail(w.detail[size_t(o)]);
                style_[id * 2 + size_t(o)] = style(w.style[size_t(o)]);
            }
        }
    }
    by_label_.resize(label_names_.size());
    for (uint32_t id = 0; id < n; ++id) by_label_[label_[id]].parts.push_back(id);
#pragma omp parallel for schedule(dynamic, 1)
    for (long long l = 0; l < (long long)by_label_.size(); ++l) {
        LabelIndex& li = by_label_[size_t(l)];
        li.sketch.resize(size_t(views_));
        for (uint32_t at = 0; at < li.parts.size(); ++at) {
            const size_t id = li.parts[at];
            for (int view = 0; view < views_; ++view)
                li.sketch[size_t(view)].add(at, sketch_[id * size_t(views_) + size_t(view)]);
            for (int o = 0; o < 2; ++o) {
                li.detail[size_t(o)].add(at, detail_[id * 2 + size_t(o)]);
                li.style[size_t(o)].add(at, style_[id * 2 + size_t(o)]);
            }
        }
    }
}

index::SparseHistogram RetrievalIndex::histogram(index::Term term, const std::vector<uint16_t>& words) const {
    return to_histogram(words, stats_[size_t(term)]);
}

namespace {

// One label's similarities, by its own image ids, then written at its parts' ids.
void scatter(const index::InvertedIndex& ix, const index::SparseHistogram& h, const std::vector<uint32_t>& parts,
             std::vector<double>& out) {
    thread_local std::vector<double> by_place;
    ix.similarities(h, by_place);
    for (size_t at = 0; at < by_place.size(); ++at) out[parts[at]] = by_place[at];
}

}  // namespace

void RetrievalIndex::sketch_similarities(const index::SparseHistogram& h, int view, std::span<const uint16_t> labels,
                                         std::vector<double>& out) const {
    for (uint16_t l : labels) scatter(by_label_[l].sketch[size_t(view)], h, by_label_[l].parts, out);
}

void RetrievalIndex::common_view_similarities(index::Term term, uint32_t part, std::span<const uint16_t> labels,
                                              std::array<std::vector<double>, 2>& out) const {
    for (uint16_t l : labels)
        for (int o = 0; o < 2; ++o) {
            const LabelIndex& li = by_label_[l];
            if (term == index::Term::Detail)
                scatter(li.detail[size_t(o)], detail(part, o), li.parts, out[size_t(o)]);
            else
                scatter(li.style[size_t(o)], style(part, o), li.parts, out[size_t(o)]);
        }
}

int RetrievalIndex::first_part_labelled(uint32_t model, uint16_t label) const {
    for (uint32_t id = first_part_[model]; id < first_part_[model + 1]; ++id)
        if (label_[id] == label) return int(id - first_part_[model]);
    return -1;
}

Candidate score_candidate(const RetrievalIndex& ix, const Query& q, uint32_t id) {
    const PartRef& r = ix.part(id);
    const database::Model& m = ix.db().models[r.model];
    Candidate c;
    c.part = r;
    c.sketch_term = sketch_term(ix, q, id);
    // Omega: the placed parts whose label neighbours the candidate's in its own model.
    std::set<std::string> adjacent;
    for (int n : m.neighbours(int(r.part))) adjacent.insert(m.parts[size_t(n)].label);
    double detail = 0.0, style = 0.0;
    for (const PartRef& placed : q.placed) {
        const std::string& label = ix.db().models[placed.model].parts[placed.part].label;
        if (!adjacent.count(label)) continue;
        ++c.context_size;
        uint32_t pid = ix.id_of(placed);
        int theta = part_labelled(m, label);
        if (q.scoring.detail == DetailTerm::AsWritten)
            detail += common_view_similarity(&ix.detail(pid, 0), &ix.detail(id, 0));
        else if (theta >= 0)
            detail += common_view_similarity(&ix.detail(pid, 0), &ix.detail(ix.id_of({r.model, uint32_t(theta)}), 0));
        if (theta >= 0)
            style += common_view_similarity(&ix.style(pid, 0), &ix.style(ix.id_of({r.model, uint32_t(theta)}), 0));
    }
    if (c.context_size > 0) {
        c.detail_term = detail / c.context_size;
        c.style_term = style / c.context_size;
    }
    c.score = c.sketch_term + q.lambda1 * c.detail_term + q.lambda2 * c.style_term;
    return c;
}

namespace {

// With neutral_empty_context, the candidates without context take the mean context terms of
// those with it (of the same search space), and their scores are made again.
void neutralise_empty_context(std::vector<Candidate>& out, const Query& q) {
    if (!q.scoring.neutral_empty_context) return;
    double detail = 0.0, style = 0.0;
    int with = 0;
    for (const Candidate& c : out)
        if (c.context_size > 0) detail += c.detail_term, style += c.style_term, ++with;
    if (with == 0) return;
    for (Candidate& c : out)
        if (c.context_size == 0) {
            c.detail_term = detail / with;
            c.style_term = style / with;
            c.score = c.sketch_term + q.lambda1 * c.detail_term + q.lambda2 * c.style_term;
        }
}

// The search space from membership of each candidate in A1, A2, A3: E = A1 ∩ A2 ∩ A3 as the
// paper reduces it, as long as that leaves a full page of results; the context sets are
// word-sharing tests between drawings of different labels (a seat and a back), which with
// large vocabularies can share no word at all, and a context that empties the list would
// leave the user with nothing to pick. Then A1 ∩ (A2 ∪ A3), then A1: the sketch decides who
// is in, the context only reorders.
std::vector<uint32_t> choose_space(const std::vector<uint32_t>& ids, const std::vector<std::array<bool, 3>>& in,
                                   size_t top) {
    std::vector<uint32_t> all, some, sketch;
    for (size_t i = 0; i < ids.size(); ++i) {
        if (!in[i][0]) continue;
        sketch.push_back(ids[i]);
        if (in[i][1] || in[i][2]) some.push_back(ids[i]);
        if (in[i][1] && in[i][2]) all.push_back(ids[i]);
    }
    if (all.size() >= top) return all;
    if (some.size() >= top) return some;
    return sketch;
}

}  // namespace

namespace {

// One placed part's context similarities with every part (by part id, one array per common-view
// orientation): its detail drawings against each part's, its style drawings against each
// part's. The two orientations' mean is common_view_similarity(), computed the same way.
struct PlacedTerms {
    uint16_t label = 0;
    std::array<std::vector<double>, 2> detail, style;
    double detail_with(uint32_t id) const { return 0.5 * (detail[0][id] + detail[1][id]); }
    double style_with(uint32_t id) const { return 0.5 * (style[0][id] + style[1][id]); }
    bool shares_detail(uint32_t id) const { return detail[0][id] > 0.0 || detail[1][id] > 0.0; }
    bool shares_style(uint32_t id) const { return style[0][id] > 0.0 || style[1][id] > 0.0; }
};

// score_candidate() from the similarities computed once: the same terms, added in the same
// order, so the same doubles.
Candidate score_from_terms(const RetrievalIndex& ix, const Query& q, uint32_t id, const std::vector<double>& sketch,
                           const std::vector<PlacedTerms>& placed) {
    const PartRef& r = ix.part(id);
    const uint32_t first = ix.id_of({r.model, 0});
    const std::span<const uint16_t> adjacent = ix.neighbour_labels(id);
    Candidate c;
    c.part = r;
    c.sketch_term = sketch[id];
    double detail = 0.0, style = 0.0;
    for (const PlacedTerms& t : placed) {
        if (std::find(adjacent.begin(), adjacent.end(), t.label) == adjacent.end()) continue;
        ++c.context_size;
        const int theta = ix.first_part_labelled(r.model, t.label);
        if (q.scoring.detail == DetailTerm::AsWritten)
            detail += t.detail_with(id);
        else if (theta >= 0)
            detail += t.detail_with(first + uint32_t(theta));
        if (theta >= 0) style += t.style_with(first + uint32_t(theta));
    }
    if (c.context_size > 0) {
        c.detail_term = detail / c.context_size;
        c.style_term = style / c.context_size;
    }
    c.score = c.sketch_term + q.lambda1 * c.detail_term + q.lambda2 * c.style_term;
    return c;
}

}  // namespace

std::vector<Candidate> retrieve(const RetrievalIndex& ix, const Query& q) {
    check(ix, q);
    const uint32_t n = uint32_t(ix.part_count());
    // Every similarity the query needs, each from one pass over the postings of its words in one
    // label's index: the sketch with the candidates' drawings in the query's view; each placed
    // part's detail drawings with the candidates' (within category, with its own label's too);
    // its style drawings with its own label's, the counterparts theta_M. The arrays are kept
    // from query to query, one set per thread, so that a query does not allocate (and fault
    // in) them again.
    std::vector<bool> compatible(ix.label_count());
    std::vector<uint16_t> wanted;
    for (uint16_t l = 0; l < compatible.size(); ++l)
        if ((compatible[l] = database::labels_compatible(q.label, ix.label_name(l)))) wanted.push_back(l);
    thread_local std::vector<double> sketch, in_view;
    thread_local std::vector<PlacedTerms> placed;
    sketch.assign(n, 0.0);
    if (!q.sketch.empty()) {
        // The best over the nearby views, in the order sketch_term() takes them (max is exact,
        // so the order cannot change a value).
        const std::span<const int> views = searched_views(ix, q);
        ix.sketch_similarities(q.sketch, views[0], wanted, sketch);
        for (size_t k = 1; k < views.size(); ++k) {
            in_view.assign(n, 0.0);
            ix.sketch_similarities(q.sketch, views[k], wanted, in_view);
            for (uint32_t id = 0; id < n; ++id) sketch[id] = std::max(sketch[id], in_view[id]);
        }
    }
    placed.resize(q.placed.size());
    for (size_t k = 0; k < q.placed.size(); ++k) {
        const uint32_t pid = ix.id_of(q.placed[k]);
        PlacedTerms& t = placed[k];
        t.label = ix.label_of(pid);
        for (auto* a : {&t.detail, &t.style})
            for (std::vector<double>& v : *a) v.assign(n, 0.0);
        std::vector<uint16_t> detail_labels = wanted;
        if (q.scoring.detail == DetailTerm::WithinCategory && !compatible[t.label]) detail_labels.push_back(t.label);
        ix.common_view_similarities(index::Term::Detail, pid, detail_labels, t.detail);
        ix.common_view_similarities(index::Term::Style, pid, std::span<const uint16_t>(&t.label, 1), t.style);
    }
    // The candidates (a compatible label in the class group) and their membership of A1 (shares
    // a sketch word), A2 (shares detail words with a placed part) and A3 (its model's part
    // labelled like a placed part shares style words with it): what retrieve_brute_force()
    // decides from score_candidate()'s own similarities.
    const int group = database::class_group(q.object_class);
    std::vector<uint32_t> ids;
    std::vector<std::array<bool, 3>> in;
    for (uint32_t id = 0; id < n; ++id) {
        if (!ix.described(id) || ix.group_of(id) != group || !compatible[ix.label_of(id)]) continue;
        if (!q.sketch.empty() && !(sketch[id] > 0.0)) continue;  // without a sketch every part is in A1
        const PartRef& r = ix.part(id);
        bool in_a2 = placed.empty(), in_a3 = placed.empty();
        for (const PlacedTerms& t : placed) {
            in_a2 = in_a2 || t.shares_detail(id);
            const int theta = ix.first_part_labelled(r.model, t.label);
            in_a3 = in_a3 || (theta >= 0 && t.shares_style(ix.id_of({r.model, uint32_t(theta)})));
        }
        ids.push_back(id);
        in.push_back({true, in_a2, in_a3});
    }
    std::vector<Candidate> out;
    for (uint32_t id : choose_space(ids, in, q.top)) out.push_back(score_from_terms(ix, q, id, sketch, placed));
    neutralise_empty_context(out, q);
    rank(out, ix, q.top);
    return out;
}

std::vector<Candidate> retrieve_brute_force(const RetrievalIndex& ix, const Query& q) {
    check(ix, q);
    std::vector<uint32_t> ids;
    std::vector<std::array<bool, 3>> in;
    for (uint32_t id = 0; id < ix.part_count(); ++id) {
        if (!is_candidate(ix, q, id)) continue;
        // The same search space, decided from the similarities themselves.
        bool in_a1 = q.sketch.empty() || sketch_term(ix, q, id) > 0.0;
        bool in_a2 = q.placed.empty(), in_a3 = q.placed.empty();
        const PartRef& r = ix.part(id);
        const database::Model& m = ix.db().models[r.model];
        for (const PartRef& placed : q.placed) {
            uint32_t pid = ix.id_of(placed);
            for (int o = 0; o < 2; ++o)
                in_a2 = in_a2 || index::cosine_similarity(ix.detail(pid, o), ix.detail(id, o)) > 0.0;
            int theta = part_labelled(m, ix.db().models[placed.model].parts[placed.part].label);
            if (theta >= 0)
                for (int o = 0; o < 2; ++o)
                    in_a3 = in_a3 || index::cosine_similarity(ix.style(pid, o),
                                                              ix.style(ix.id_of({r.model, uint32_t(theta)}), o)) > 0.0;
        }
        if (!in_a1) continue;
        ids.push_back(id);
        in.push_back({in_a1, in_a2, in_a3});
    }
    std::vector<Candidate> out;
    for (uint32_t id : choose_space(ids, in, q.top)) out.push_back(score_candidate(ix, q, id));
    neutralise_empty_context(out, q);
    rank(out, ix, q.top);
    return out;
}

Query canvas_query(const RetrievalIndex& index, database::ObjectClass object_class, std::string label,
                   index::SparseHistogram sketch, glm::vec3 toward_camera, std::vector<PartRef> placed,
                   const QuerySettings& settings) {
    Query q;
    static_cast<QuerySettings&>(q) = settings;
    q.object_class = object_class;
    q.label = std::move(label);
    q.sketch = std::move(sketch);
    q.view = contours::ViewSphere(index.views()).nearest(toward_camera);
    q.placed = std::move(placed);
    return q;
}

}  // namespace s2d::retrieval
