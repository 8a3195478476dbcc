#include "engine/index/inverted_index.h"

#include <algorithm>
#include <stdexcept>

namespace s2d::index {

void rank(std::vector<Match>& matches, size_t top) {
    auto better = [](const Match& a, const Match& b) {
        return a.score != b.score ? a.score > b.score : a.image < b.image;
    };
    if (matches.size() > top) {
        std::partial_sort(matches.begin(), matches.begin() + std::ptrdiff_t(top), matches.end(), better);
        matches.resize(top);
    } else {
        std::sort(matches.begin(), matches.end(), better);
    }
}

void InvertedIndex::add(uint32_t id, const SparseHistogram& histogram) {
    if (id < slot_of_.size() && slot_of_[id] != UINT32_MAX)
        throw std::invalid_argument("image id " + std::to_string(id) + " added twice");
    uint32_t slot = uint32_t(histograms_.size());
    if (id >= slot_of_.size()) slot_of_.resize(size_t(id) + 1, UINT32_MAX);
    slot_of_[id] = slot;
    ids_are_slots_ = ids_are_slots_ && id == slot;
    ids_.push_back(id);
    histograms_.push_back(histogram);
    for (size_t i = 0; i < histogram.words.size(); ++i) {
        uint32_t w = histogram.words[i];
        if (w >= postings_.size()) postings_.resize(size_t(w) + 1);
        postings_[w].push_back({slot, histogram.weights[i]});
    }
}

std::vector<Match> InvertedIndex::query(const SparseHistogram& q, size_t top) const {
    if (q.norm <= 0.0) return {};
    // Accumulate over the query's words in ascending order: per image, the products arrive in
    // the order cosine_similarity() adds them, so the scores are bit for bit the same. Every
    // product is positive (weights are), so a zero accumulator means "shares no word".
    std::vector<double> dot(histograms_.size(), 0.0);
    for (size_t i = 0; i < q.words.size(); ++i) {
        uint32_t w = q.words[i];
        if (w >= postings_.size()) continue;
        const double qw = double(q.weights[i]);
        for (const Posting& p : postings_[w]) dot[p.slot] += qw * double(p.weight);
    }
    // Keep the best `top` while scanning, rather than collecting every candidate.
    std::vector<Match> matches;
    matches.reserve(std::min(top, dot.size()) * 2 + 16);
    for (uint32_t slot = 0; slot < dot.size(); ++slot) {
        if (dot[slot] == 0.0) continue;
        matches.push_back({ids_[slot], dot[slot] / (q.norm * histograms_[slot].norm)});
        if (matches.size() >= 2 * top + 16) rank(matches, top);
    }
    rank(matches, top);
    return matches;
}

std::vector<uint32_t> InvertedIndex::candidates(const SparseHistogram& q) const {
    std::vector<uint32_t> out;
    for (uint32_t w : q.words)
        if (w < postings_.size())
            for (const Posting& p : postings_[w]) out.push_back(ids_[p.slot]);
    std::sort(out.begin(), out.end());
    out.erase(std::unique(out.begin(), out.end()), out.end());
    return out;
}

void InvertedIndex::similarities(const SparseHistogram& q, std::vector<double>& out) const {
    out.assign(slot_of_.size(), 0.0);
    if (q.norm <= 0.0) return;
    // As in query(): the products reach each image in cosine_similarity()'s order. When ids are
    // the slots (images added as 0, 1, 2, ...: the retrieval index's), the dot products are
    // summed in `out` itself, which a caller can keep from query to query: no allocation.
    std::vector<double> by_slot;
    std::vector<double>& dot = ids_are_slots_ ? out : (by_slot.assign(histograms_.size(), 0.0), by_slot);
    for (size_t i = 0; i < q.words.size(); ++i) {
        uint32_t w = q.words[i];
        if (w >= postings_.size()) continue;
        const double qw = double(q.weights[i]);
        for (const Posting& p : postings_[w]) dot[p.slot] += qw * double(p.weight);
    }
    for (uint32_t slot = 0; slot < histograms_.size(); ++slot)
        if (dot[slot] != 0.0) out[ids_[slot]] = dot[slot] / (q.norm * histograms_[slot].norm);
}

std::vector<Match> InvertedIndex::brute_force(const SparseHistogram& q, size_t top) const {
    std::vector<Match> matches;
    for (size_t slot = 0; slot < histograms_.size(); ++slot) {
        double s = cosine_similarity(q, histograms_[slot]);
        if (s > 0.0) matches.push_back({ids_[slot], s});
    }
    rank(matches, top);
    return matches;
}

double InvertedIndex::score(const SparseHistogram& q, uint32_t id) const {
    if (id >= slot_of_.size() || slot_of_[id] == UINT32_MAX)
        throw std::out_of_range("image id " + std::to_string(id) + " is not indexed");
    return cosine_similarity(q, histograms_[slot_of_[id]]);
}

}  // namespace s2d::index
