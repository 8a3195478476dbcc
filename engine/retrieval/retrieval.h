#pragma once
// Context-based part retrieval: the relevance score of the paper's Eq. 1,
//
//   score(p) = s(c_user, c(p)) + 1/|Omega| sum_{p' in Omega} [ l1 s_detail(c(p'), c(p))
//                                                             + l2 s(c(p'), c(theta_M(p'))) ]
//
// c(p) for the sketch term: p's drawing from the precomputed view nearest the user's, or the
// best match among the few nearest (Query::nearby_views: a canvas lies between precomputed
// views, and a person's view is a few degrees off the canvas's); the
// part-to-part terms compare drawings from the common view, averaged over its two
// orientations (s_detail on the centre windows). Omega: the placed parts whose label is
// adjacent to p's in p's source model M; theta_M(p'): the part of M labelled like p'.
// Candidates: parts of a compatible label in the class group. The search space is the
// intersection of the three terms' candidate sets (E = A1 ∩ A2 ∩ A3: the parts whose drawing
// shares a word with the sketch, with a placed part, or whose counterpart of a placed part
// shares one with it), a term without placed parts leaving the others unconstrained; when E
// holds fewer than `top` parts, A1 ∩ (A2 ∪ A3), and then A1 (retrieval.cpp says why).
// retrieve() scores every term through the inverted indexes, one pass over the postings of
// the sketch's and each placed part's words in the index of each label it reads, and equals
// score_candidate() on every part of the same space bit for bit (retrieve_brute_force;
// tests/retrieval_test.cpp).
#include <array>
#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/store.h"
#include "engine/index/inverted_index.h"
#include "engine/index/tfidf.h"

namespace s2d::retrieval {

struct PartRef {
    uint32_t model = 0, part = 0;
    bool operator==(const PartRef&) const = default;
};

// TF-IDF histograms and inverted indexes of a database's words, built at load time.
class RetrievalIndex {
public:
    explicit RetrievalIndex(const database::Database& db);

    const database::Database& db() const { return *db_; }
    size_t part_count() const { return parts_.size(); }
    const PartRef& part(uint32_t id) const { return parts_[id]; }
    uint32_t id_of(PartRef p) const { return first_part_[p.model] + p.part; }
    int views() const { return views_; }
    // The views in order of their angle from `view` (itself first), the nearest kMaxNearbyViews.
    static constexpr int kMaxNearbyViews = 16;
    std::span<const int> nearby_views(int view) const {
        const int k = std::min(kMaxNearbyViews, views_);
        return {nearby_.data() + size_t(view) * size_t(k), size_t(k)};
    }
    // Whether the part has words (database::has_words): a database still building has them
    // for its finished class groups only, and the others are never candidates.
    bool described(uint32_t id) const { return described_[id]; }

    // Histogram of a drawing's words in a term's vocabulary and statistics.
    index::SparseHistogram histogram(index::Term term, const std::vector<uint16_t>& words) const;
    const index::SparseHistogram& sketch(uint32_t part, int view) const {
        return sketch_[size_t(part) * views_ + view];
    }
    const index::SparseHistogram& detail(uint32_t part, int o) const { return detail_[size_t(part) * 2 + o]; }
    const index::SparseHistogram& style(uint32_t part, int o) const { return style_[size_t(part) * 2 + o]; }

    // Cosine similarities with every part of the given labels at once (InvertedIndex::
    // similarities), written by part id into `out` (part_count() long; the entries of parts of
    // other labels are left as they are): of `h` with each part's drawing in view `view`; of
    // `part`'s common-view drawings of a term (detail or style) with each part's, one array
    // per orientation, each orientation against the same one.
    void sketch_similarities(const index::SparseHistogram& h, int view, std::span<const uint16_t> labels,
                             std::vector<double>& out) const;
    void common_view_similarities(index::Term term, uint32_t part, std::span<const uint16_t> labels,
                                  std::array<std::vector<double>, 2>& out) const;

    // Labels as small numbers, for the scoring loops: a part's label, the labels of its
    // neighbours in its own model (each once), the first part of a model with a label
    // (theta_M; -1 when none), and a number's label.
    uint16_t label_of(uint32_t part) const { return label_[part]; }
    std::span<const uint16_t> neighbour_labels(uint32_t part) const {
        return {neighbour_labels_.data() + neighbour_begin_[part], neighbour_begin_[part + 1] - neighbour_begin_[part]};
    }
    int first_part_labelled(uint32_t model, uint16_t label) const;
    const std::string& label_name(uint16_t label) const { return label_names_[label]; }
    size_t label_count() const { return label_names_.size(); }
    int group_of(uint32_t part) const { return group_[part]; }

private:
    const database::Database* db_;
    int views_ = 0;
    std::vector<int> nearby_;  // per view, nearby_views()
    std::vector<PartRef> parts_;
    std::vector<uint32_t> first_part_;
    std::vector<bool> described_;
    std::vector<std::string> label_names_;
    std::vector<uint16_t> label_;
    std::vector<uint8_t> group_;
    std::vector<uint16_t> neighbour_labels_;
    std::vector<uint32_t> neighbour_begin_;  // part_count() + 1 offsets into neighbour_labels_
    std::array<index::WordStatistics, index::kTermCount> stats_;
    std::vector<index::SparseHistogram> sketch_, detail_, style_;
    // The parts of one label and their drawings' inverted indexes (image id: the part's place
    // in `parts`): a query reads the postings of the labels it scores (the candidates', and the
    // placed parts' counterparts), not those of every part of the database.
    struct LabelIndex {
        std::vector<uint32_t> parts;                        // part ids, ascending
        std::vector<index::InvertedIndex> sketch;           // one per view
        std::array<index::InvertedIndex, 2> detail, style;  // one per orientation
    };
    std::vector<LabelIndex> by_label_;
};

// Readings of Eq. 1's context terms that the paper leaves open (docs/evaluation.md measures
// them). The defaults are the paper as written.
enum class DetailTerm {
    AsWritten,       // s_detail(c(p'), c(p)): the placed part against the candidate, different labels
    WithinCategory,  // s_detail(c(p'), c(theta_M(p'))): against the candidate model's part labelled like p'
};
struct ContextScoring {
    DetailTerm detail = DetailTerm::AsWritten;
    // A candidate whose Omega is empty (no placed label neighbours it in its model) gets the
    // mean context terms of the candidates that have one, instead of 0: no hidden penalty.
    bool neutral_empty_context = false;
    bool operator==(const ContextScoring&) const = default;
};

// How a query is scored, whatever is sketched: Eq. 1's weights, the length of the list, the
// views the sketch term looks in and how the context terms are read.
struct QuerySettings {
    double lambda1 = 0.5, lambda2 = 0.5;
    size_t top = 10;
    // The sketch term is the sketch's best match over this many precomputed views nearest
    // `view` (1 to kMaxNearbyViews, at most the database's views; 1: that view alone, the paper as
    // written). Three was chosen by part recall on a training draw of sketches
    // (docs/evaluation-results.md).
    int nearby_views = 3;
    ContextScoring scoring;
};

struct Query : QuerySettings {
    database::ObjectClass object_class = database::ObjectClass::Chair;
    std::string label;              // the part being sketched
    index::SparseHistogram sketch;  // the user's sketch in the sketch vocabulary
    int view = 0;                   // the precomputed view nearest the user's
    std::vector<PartRef> placed;    // parts already in the design
};

// The query for a sketch of a `label` part on a canvas that looks along `toward_camera` (the
// direction from the object to the viewer): matched from the precomputed view nearest it.
Query canvas_query(const RetrievalIndex& index, database::ObjectClass object_class, std::string label,
                   index::SparseHistogram sketch, glm::vec3 toward_camera, std::vector<PartRef> placed,
                   const QuerySettings& settings);

struct Candidate {
    PartRef part;
    double score = 0.0;
    double sketch_term = 0.0;  // s(c_user, c(p))
    double detail_term = 0.0;  // 1/|Omega| sum s_detail, before lambda1
    double style_term = 0.0;   // 1/|Omega| sum s(c(p'), c(theta_M(p'))), before lambda2
    int context_size = 0;      // |Omega|
};

// The ranked candidates (best first; ties by part id) over the reduced search space.
std::vector<Candidate> retrieve(const RetrievalIndex& index, const Query& query);
// Every candidate of the query's label and class group, scored by Eq. 1, restricted to the
// same search space, ranked: what retrieve() must equal.
std::vector<Candidate> retrieve_brute_force(const RetrievalIndex& index, const Query& query);
// Eq. 1 for one candidate.
Candidate score_candidate(const RetrievalIndex& index, const Query& query, uint32_t part);

}  // namespace s2d::retrieval
