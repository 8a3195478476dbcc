// Eq. 1 over a small generated database: the score by hand, its special cases, retrieval by
// inverted index equal to brute force, a part finding itself, and bad queries.
#include <set>

#include <gtest/gtest.h>

#include "database/default_database.h"
#include "database/view_build.h"
#include "engine/contours/contour_cpu.h"
#include "engine/contours/view_sphere.h"
#include "engine/features/normalize.h"
#include "engine/evaluation/human_sketch.h"
#include "engine/retrieval/retrieval.h"
#include "engine/retrieval/sketch_encoder.h"
#include "engine/session/session_state.h"
#include "engine/retrieval/whole_object.h"
#include "engine/retrieval/whole_object_cache.h"
#include "engine/io/atomic_file.h"
#include "tests/support/test_meshes.h"
#include "tests/support/small_views.h"

namespace s2d {
namespace {

using retrieval::PartRef;

const database::Database& db() {
    static database::Database d =
        testing::small_generated_database(20);  // 6 chairs, 4 tables, ... one or more of every class
    return d;
}

const retrieval::RetrievalIndex& ix() {
    static retrieval::RetrievalIndex i(db());
    return i;
}

// The first part labelled `label` in a model of class c, as (model, part).
PartRef find(database::ObjectClass c, const std::string& label, int skip = 0) {
    for (uint32_t m = 0; m < db().models.size(); ++m) {
        if (db().models[m].object_class != c) continue;
        for (uint32_t p = 0; p < db().models[m].parts.size(); ++p)
            if (db().models[m].parts[p].label == label && skip-- == 0) return {m, p};
    }
    ADD_FAILURE() << "no " << label;
    return {};
}

retrieval::Query part_query(database::ObjectClass c, const std::string& label, PartRef sketched, int view,
                            std::vector<PartRef> placed) {
    retrieval::Query q;
    q.object_class = c;
    q.label = label;
    q.view = view;
    q.sketch = ix().sketch(ix().id_of(sketched), view);
    q.placed = std::move(placed);
    q.top = 1000;
    return q;
}

retrieval::Query back_query(PartRef sketched, int view, std::vector<PartRef> placed) {
    return part_query(database::ObjectClass::Chair, "back", sketched, view, std::move(placed));
}

TEST(Retrieval, ScoreEqualsEquationOneByHand) {
    PartRef seat = find(database::ObjectClass::Chair, "seat", 1);
    PartRef sketched = find(database::ObjectClass::Chair, "back", 2);
    retrieval::Query q = back_query(sketched, 3, {seat});
    q.lambda1 = 0.3;
    q.lambda2 = 0.7;
    PartRef candidate = find(database::ObjectClass::Chair, "back", 4);
    uint32_t id = ix().id_of(candidate), sid = ix().id_of(seat);
    const database::Model& m = db().models[candidate.model];
    // By hand: the candidate's back touches its seat, so Omega = {the placed seat}.
    double s = index::cosine_similarity(q.sketch, ix().sketch(id, 3));
    double detail = 0.5 * (index::cosine_similarity(ix().detail(sid, 0), ix().detail(id, 0)) +
                           index::cosine_similarity(ix().detail(sid, 1), ix().detail(id, 1)));
    uint32_t theta = ix().id_of({candidate.model, uint32_t(m.parts_labelled("seat")[0])});
    double style = 0.5 * (index::cosine_similarity(ix().style(sid, 0), ix().style(theta, 0)) +
                          index::cosine_similarity(ix().style(sid, 1), ix().style(theta, 1)));
    retrieval::Candidate c = retrieval::score_candidate(ix(), q, id);
    EXPECT_EQ(c.context_size, 1);
    EXPECT_NEAR(c.score, s + 0.3 * detail + 0.7 * style, 1e-12);
    EXPECT_NEAR(c.sketch_term, s, 1e-12);
    EXPECT_GT(c.style_term, 0.0);
}

// The detail term read within one category compares the placed part with the candidate
// model's own part of that label (as the style term does), not with the candidate: a placed
// fuselage against a candidate wing's own fuselage. (Not chairs' seats: a flat seat seen from
// above, its common view, has nothing inside its outline, so no detail words.)
TEST(Retrieval, DetailTermWithinOneCategory) {
    const database::ObjectClass plane = database::ObjectClass::Airplane;
    PartRef fuselage = find(plane, "fuselage", 0);
    PartRef sketched = find(plane, "wings", 2);
    retrieval::Query q = part_query(plane, "wings", sketched, 3, {fuselage});
    q.scoring.detail = retrieval::DetailTerm::WithinCategory;
    int checked = 0;
    for (uint32_t model = 0; model < db().models.size(); ++model) {
        const database::Model& m = db().models[model];
        if (m.object_class != plane || model == sketched.model || model == fuselage.model) continue;
        PartRef candidate{model, uint32_t(m.parts_labelled("wings")[0])};
        PartRef own{model, uint32_t(m.parts_labelled("fuselage")[0])};
        uint32_t id = ix().id_of(candidate), fid = ix().id_of(fuselage), theta = ix().id_of(own);
        ASSERT_FALSE(ix().detail(theta, 0).empty() || ix().detail(theta, 1).empty())
            << m.name << ": a fuselage has detail words";
        ++checked;
        double detail = 0.5 * (index::cosine_similarity(ix().detail(fid, 0), ix().detail(theta, 0)) +
                               index::cosine_similarity(ix().detail(fid, 1), ix().detail(theta, 1)));
        retrieval::Candidate c = retrieval::score_candidate(ix(), q, id);
        EXPECT_NEAR(c.detail_term, detail, 1e-12) << m.name;
        EXPECT_LT(detail, 1.0 - 1e-6) << m.name << ": another airplane's fuselage is another drawing";
        // The candidate's own fuselage placed: the within-category detail term is at its maximum.
        retrieval::Query mine = part_query(plane, "wings", sketched, 3, {own});
        mine.scoring.detail = retrieval::DetailTerm::WithinCategory;
        EXPECT_NEAR(retrieval::score_candidate(ix(), mine, id).detail_term, 1.0, 1e-9) << m.name;
    }
    EXPECT_GE(checked, 1) << "no third airplane";
}

// With neutral empty context, candidates that no placed part neighbours get the mean context
// terms of the others, and the ranking equals the brute-force one. Tried for every pair of
// chair labels; at least one pair has candidates both with and without context.
TEST(Retrieval, NeutralEmptyContextGivesTheMeanTerms) {
    const std::vector<std::string> labels = {"seat", "back", "legs"};
    int mixed = 0;
    for (const std::string& sketched_label : labels)
        for (const std::string& placed_label : labels) {
            if (placed_label == sketched_label) continue;
            retrieval::Query q = back_query(find(database::ObjectClass::Chair, sketched_label, 2), 3,
                                            {find(database::ObjectClass::Chair, placed_label, 1)});
            q.label = sketched_label;
            q.scoring.neutral_empty_context = true;
            std::vector<retrieval::Candidate> out = retrieval::retrieve(ix(), q);
            double detail = 0.0, style = 0.0;
            int with = 0, without = 0;
            for (const retrieval::Candidate& c : out)
                if (c.context_size > 0) detail += c.detail_term, style += c.style_term, ++with;
            for (const retrieval::Candidate& c : out)
                if (c.context_size == 0 && with > 0) {
                    ++without;
                    EXPECT_NEAR(c.detail_term, detail / with, 1e-12) << sketched_label << " with " << placed_label;
                    EXPECT_NEAR(c.style_term, style / with, 1e-12);
                    EXPECT_NEAR(c.score, c.sketch_term + q.lambda1 * c.detail_term + q.lambda2 * c.style_term, 1e-12);
                }
            mixed += with > 0 && without > 0;
            std::vector<retrieval::Candidate> brute = retrieval::retrieve_brute_force(ix(), q);
            ASSERT_EQ(out.size(), brute.size());
            for (size_t i = 0; i < out.size(); ++i)
                EXPECT_EQ(out[i].part, brute[i].part) << sketched_label << " rank " << i;
        }
    EXPECT_GT(mixed, 0);
}

TEST(Retrieval, LambdasZeroOrNoContextLeaveTheSketchTermAlone) {
    PartRef seat = find(database::ObjectClass::Chair, "seat", 0);
    retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", 1), 2, {seat});
    q.lambda1 = q.lambda2 = 0.0;
    for (const retrieval::Candidate& c : retrieval::retrieve(ix(), q)) EXPECT_EQ(c.score, c.sketch_term);
    retrieval::Query empty = back_query(find(database::ObjectClass::Chair, "back", 1), 2, {});
    for (const retrieval::Candidate& c : retrieval::retrieve(ix(), empty)) {
        EXPECT_EQ(c.context_size, 0);
        EXPECT_EQ(c.score, c.sketch_term);
    }
}

TEST(Retrieval, InvertedIndexEqualsBruteForce) {
    int queries = 0;
    for (int k = 0; k < 4; ++k)
        for (int view : {0, 3, 5}) {
            std::vector<PartRef> placed;
            if (k % 2) placed.push_back(find(database::ObjectClass::Chair, "seat", k));
            if (k == 3) placed.push_back(find(database::ObjectClass::Chair, "legs", 0));
            retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", k), view, placed);
            // Both readings of the detail term: within category it compares other labels' parts;
            // the sketch term from the nearest view alone and as the best of the nearest few.
            for (retrieval::DetailTerm detail :
                 {retrieval::DetailTerm::AsWritten, retrieval::DetailTerm::WithinCategory})
                for (int nearby : {1, 3, 6}) {
                    q.scoring.detail = detail;
                    q.nearby_views = nearby;
                    std::vector<retrieval::Candidate> a = retrieval::retrieve(ix(), q),
                                                      b = retrieval::retrieve_brute_force(ix(), q);
                    ASSERT_EQ(a.size(), b.size()) << "query " << k << " view " << view;
                    for (size_t i = 0; i < a.size(); ++i) {
                        EXPECT_EQ(a[i].part, b[i].part);
                        EXPECT_EQ(a[i].score, b[i].score);
                    }
                    ++queries;
                }
        }
    EXPECT_EQ(queries, 72);
}

// The nearby views are the view itself, then the others by angle; the sketch term is the best
// cosine over the first nearby_views of them.
TEST(Retrieval, NearbyViewsAreByAngleAndTheSketchTermIsTheirBest) {
    const contours::ViewSphere sphere(ix().views());
    for (int view = 0; view < ix().views(); ++view) {
        const std::span<const int> near = ix().nearby_views(view);
        ASSERT_EQ(int(near.size()), ix().views()) << "the small database has fewer views than kMaxNearbyViews";
        EXPECT_EQ(near[0], view);
        for (size_t i = 2; i < near.size(); ++i)
            EXPECT_GE(glm::dot(sphere[view].toward_camera, sphere[near[i - 1]].toward_camera),
                      glm::dot(sphere[view].toward_camera, sphere[near[i]].toward_camera) - 1e-6f);
    }
    const PartRef back = find(database::ObjectClass::Chair, "back", 1);
    retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", 0), 2, {});
    q.lambda1 = q.lambda2 = 0.0;
    for (int nearby : {1, 2, 4}) {
        q.nearby_views = nearby;
        double best = 0.0;
        for (int i = 0; i < nearby; ++i)
            best = std::max(best, index::cosine_similarity(
                                      q.sketch, ix().sketch(ix().id_of(back), ix().nearby_views(2)[size_t(i)])));
        EXPECT_EQ(retrieval::score_candidate(ix(), q, ix().id_of(back)).sketch_term, best);
    }
    q.nearby_views = 0;
    EXPECT_THROW(retrieval::retrieve(ix(), q), std::invalid_argument);
    q.nearby_views = retrieval::RetrievalIndex::kMaxNearbyViews + 1;
    EXPECT_THROW(retrieval::retrieve(ix(), q), std::invalid_argument);
    // More than the database has: all of them.
    q.nearby_views = retrieval::RetrievalIndex::kMaxNearbyViews;
    double best = 0.0;
    for (int view = 0; view < ix().views(); ++view)
        best = std::max(best, index::cosine_similarity(q.sketch, ix().sketch(ix().id_of(back), view)));
    EXPECT_EQ(retrieval::score_candidate(ix(), q, ix().id_of(back)).sketch_term, best);
}

// A trace of a part's drawing, as strokes on a canvas at a precomputed view, goes through the
// whole online path (strokes, normalisation, thinning, GALF, words, TF-IDF) and finds its part:
// not a self-query, whose cosine is 1 by construction.
TEST(Retrieval, ATraceOfAPartsDrawingFindsItFromEveryView) {
    const retrieval::SketchEncoder encoder(ix());
    const contours::ViewSphere sphere(ix().views());
    int queries = 0, first = 0, top3 = 0;
    for (int k = 0; k < 4; ++k) {
        const PartRef back = find(database::ObjectClass::Chair, "back", k);
        for (int view = 0; view < ix().views(); ++view) {
            assembly::CanvasView canvas;
            canvas.frame = sphere[view];
            canvas.size = session::kCanvasSize;
            evaluation::HumanSketchParams trace;
            trace.level = 0.0f;
            const features::Sketch sketch =
                evaluation::human_sketch(db().models[back.model].parts[back.part].mesh, canvas, trace, 7);
            if (sketch.strokes.empty()) continue;
            retrieval::Query q = back_query(back, view, {});
            q.sketch = encoder.encode(sketch);
            q.nearby_views = 1;
            const std::vector<retrieval::Candidate> r = retrieval::retrieve(ix(), q);
            int rank = 0;
            for (size_t i = 0; i < r.size() && !rank; ++i)
                if (r[i].part == back) rank = int(i) + 1;
            ++queries;
            first += rank == 1;
            top3 += rank >= 1 && rank <= 3;
            EXPECT_LT(r.empty() ? 0.0 : r[0].score, 1.0) << "a trace is not the stored drawing";
        }
    }
    ASSERT_GT(queries, 16);
    EXPECT_GE(top3, queries * 9 / 10) << first << " first, " << top3 << " in the top 3 of " << queries;
    EXPECT_GE(first, queries / 2) << first << " first of " << queries;
}

TEST(Retrieval, CandidatesAreOfACompatibleLabelInTheClassGroup) {
    retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", 0), 1, {});
    q.label = "seat";
    q.sketch = ix().sketch(ix().id_of(find(database::ObjectClass::Chair, "seat", 0)), 1);
    bool saw_top = false;
    for (const auto& c : retrieval::retrieve(ix(), q)) {
        const std::string& l = db().models[c.part.model].parts[c.part.part].label;
        EXPECT_TRUE(l == "seat" || l == "top") << l;
        saw_top |= l == "top";
        EXPECT_EQ(database::class_group(db().models[c.part.model].object_class), 0);
    }
    EXPECT_TRUE(saw_top) << "a table top may stand in for a seat";
}

// The search space on words chosen by hand, so that each back is in exactly the sets named:
// six chairs of a back and a seat in contact; the seat of chair 0 placed; a sketch of words
// 1, 2, 3. Back k's sketch words, its detail words against the placed seat's, and its own
// seat's style words against the placed seat's make
//   back 1: A1 A2 A3   back 2: A1 A3   back 3: A1 A2   back 5: A1 only   backs 0, 4: not in A1
// so E = {1}, A1 ∩ (A2 ∪ A3) = {1, 2, 3}, A1 = {1, 2, 3, 5}, and the space retrieve() scores
// is the first of these with at least `top` parts.
TEST(Retrieval, SearchSpaceIsTheFirstSetWithAFullPage) {
    using W = features::Words;
    database::Database hand;
    hand.views.emplace();
    hand.views->params.views = 1;
    const W back_sketch[6] = {{50}, {1, 60}, {2, 61}, {3, 62}, {63}, {1, 64}};
    const std::array<W, 2> back_detail[6] = {{W{117}, W{118}}, {W{100, 110}, W{111}}, {W{112}, W{113}},
                                             {W{114}, W{101}}, {W{100}, W{119}},      {W{115}, W{116}}};
    const std::array<W, 2> seat_style[6] = {{W{200}, W{201}}, {W{200, 210}, W{211}}, {W{212}, W{201}},
                                            {W{213}, W{214}}, {W{215}, W{216}},      {W{217}, W{218}}};
    for (int k = 0; k < 6; ++k) {
        database::Model m;
        m.name = "chair-" + std::to_string(k);
        m.object_class = database::ObjectClass::Chair;
        m.parts.resize(2);
        m.parts[0].label = "back";
        m.parts[1].label = "seat";
        m.contacts.push_back({0, 1, {}});
        hand.models.push_back(m);
        features::PartWords back, seat;
        back.sketch = {back_sketch[k]};
        back.detail = back_detail[k];
        back.style = {W{uint16_t(230 + k)}, W{uint16_t(240 + k)}};
        seat.sketch = {W{uint16_t(70 + k)}};
        seat.detail =
            k == 0 ? std::array<W, 2>{W{100}, W{101}} : std::array<W, 2>{W{uint16_t(120 + k)}, W{uint16_t(130 + k)}};
        seat.style = seat_style[k];
        hand.views->words.push_back({back, seat});
    }
    const retrieval::RetrievalIndex index(hand);
    retrieval::Query q;
    q.label = "back";
    q.sketch = index.histogram(index::Term::Sketch, {1, 2, 3});
    q.placed = {{0, 1}};
    auto space = [&](size_t top) {
        q.top = top;
        std::set<uint32_t> models;
        for (const retrieval::Candidate& c : retrieval::retrieve(index, q)) models.insert(c.part.model);
        std::vector<retrieval::Candidate> a = retrieval::retrieve(index, q),
                                          b = retrieval::retrieve_brute_force(index, q);
        EXPECT_EQ(a.size(), b.size());
        for (size_t i = 0; i < std::min(a.size(), b.size()); ++i)
            EXPECT_EQ(a[i].part, b[i].part) << "top " << top << " rank " << i;
        return models;
    };
    EXPECT_EQ(space(1), (std::set<uint32_t>{1}));
    EXPECT_EQ(space(3), (std::set<uint32_t>{1, 2, 3}));
    EXPECT_EQ(space(10), (std::set<uint32_t>{1, 2, 3, 5}));
}

TEST(Retrieval, BadQueriesAreClearErrors) {
    retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", 0), 1, {});
    q.label = "cushion";
    EXPECT_THROW(retrieval::retrieve(ix(), q), std::invalid_argument);
    q.label = "back";
    q.view = 99;
    EXPECT_THROW(retrieval::retrieve(ix(), q), std::invalid_argument);
    q.view = 0;
    q.placed = {{999, 0}};
    EXPECT_THROW(retrieval::retrieve(ix(), q), std::invalid_argument);
}

}  // namespace
}  // namespace s2d

#include "engine/retrieval/suggestions.h"

namespace s2d {
namespace {

TEST(Suggestions, DistinctAdjacentAndAtMostTheCountAsked) {
    // The user placed a back: suggest what to add next.
    retrieval::Query q = back_query(find(database::ObjectClass::Chair, "back", 0), 2, {});
    std::vector<retrieval::Candidate> results = retrieval::retrieve(ix(), q);
    ASSERT_GE(results.size(), 3u);
    for (int count : {1, 2, 3}) {
        retrieval::SuggestionParams p;
        p.count = count;
        p.top_k = 8;
        std::vector<PartRef> s = retrieval::suggest_adjacent_parts(ix(), results, {}, p);
        EXPECT_LE(s.size(), size_t(count));
        EXPECT_FALSE(s.empty());
        std::set<uint32_t> ids;
        for (const PartRef& part : s) {
            EXPECT_TRUE(ids.insert(ix().id_of(part)).second) << "duplicate suggestion";
            const database::Model& m = db().models[part.model];
            EXPECT_NE(m.parts[part.part].label, "back");
            // Adjacent, in its own model, to one of the top results.
            bool adjacent = false;
            for (size_t i = 0; i < results.size() && i < p.top_k; ++i)
                if (results[i].part.model == part.model) {
                    std::vector<int> n = m.neighbours(int(results[i].part.part));
                    adjacent |= std::find(n.begin(), n.end(), int(part.part)) != n.end();
                }
            EXPECT_TRUE(adjacent);
        }
    }
    // Labels already in the design are not suggested again.
    std::vector<PartRef> s = retrieval::suggest_adjacent_parts(ix(), results, {"seat"}, {});
    for (const PartRef& part : s) EXPECT_NE(db().models[part.model].parts[part.part].label, "seat");
    // Nor what can stand in for them: a table top serving as the seat rules out seats.
    EXPECT_FALSE(retrieval::suggest_adjacent_parts(ix(), results, {}, {}).empty());
    for (const PartRef& part : retrieval::suggest_adjacent_parts(ix(), results, {"top"}, {})) {
        EXPECT_NE(db().models[part.model].parts[part.part].label, "seat");
        EXPECT_NE(db().models[part.model].parts[part.part].label, "top");
    }
}

}  // namespace
}  // namespace s2d

#include "database/part_cutting.h"
#include "engine/geometry/primitives.h"

namespace s2d {
namespace {

// A chair of a seat and a back that touches it; the back is the same panel in every chair.
database::Model chair_of(const geometry::Mesh& seat, const std::string& name) {
    geometry::Mesh back = geometry::make_box({-0.22f, 0.50f, -0.24f}, {0.22f, 0.95f, -0.20f}, 4);
    geometry::Mesh mesh = seat;
    std::vector<std::string> labels(seat.faces.size(), "seat");
    geometry::append(mesh, back);
    labels.resize(mesh.faces.size(), "back");
    return database::cut_into_parts(mesh, labels, database::ObjectClass::Chair, name, "test");
}

geometry::Mesh round_seat(float r) {
    std::vector<glm::vec2> profile = {{r, 0.45f}, {r, 0.5f}};
    return geometry::make_revolution(profile, 48);
}

TEST(Retrieval, ContextPrefersTheCandidateOfThePlacedPartsStyle) {
    database::Database db;
    db.models.push_back(chair_of(round_seat(0.25f), "round"));
    db.models.push_back(chair_of(geometry::make_box({-0.25f, 0.45f, -0.25f}, {0.25f, 0.5f, 0.25f}, 4), "square"));
    db.models.push_back(chair_of(round_seat(0.24f), "placed"));
    db.views = database::build_view_data(db.models, testing::small_view_params(4, 128, 24, 20000, 5));
    retrieval::RetrievalIndex index(db);
    auto back_of = [&](uint32_t m) { return PartRef{m, uint32_t(db.models[m].parts_labelled("back")[0])}; };
    auto seat_of = [&](uint32_t m) { return PartRef{m, uint32_t(db.models[m].parts_labelled("seat")[0])}; };
    retrieval::Query q;
    q.object_class = database::ObjectClass::Chair;
    q.label = "back";
    q.view = 1;
    q.sketch = index.sketch(index.id_of(back_of(0)), 1);
    q.placed = {seat_of(2)};
    auto score_of = [&](uint32_t m, double l) {
        retrieval::Query qq = q;
        qq.lambda1 = qq.lambda2 = l;
        return retrieval::score_candidate(index, qq, index.id_of(back_of(m)));
    };
    // The two backs are the same panel: without context they tie.
    EXPECT_EQ(score_of(0, 0.0).score, score_of(1, 0.0).score);
    // With context the back whose own seat is round, like the placed one, wins.
    retrieval::Candidate same = score_of(0, 0.5), other = score_of(1, 0.5);
    EXPECT_GT(same.style_term, other.style_term);
    EXPECT_GT(same.score, other.score);
    // (Ranked through retrieve(), a candidate must also share detail words with the placed
    // seat, as the paper's E = A1 ∩ A2 ∩ A3 asks; these plain panels need not, so the ranking
    // is checked on the scores themselves.)
}

}  // namespace
}  // namespace s2d

#include "engine/evaluation/accuracy.h"
#include "tests/support/accuracy_checks.h"

namespace s2d {
namespace {

TEST(Evaluation, AccuracyExperimentRunsAndGivesRates) {
    evaluation::AccuracyParams p;
    p.scenarios_per_group = 4;
    p.lambdas = {{0, 0}, {0.5, 0.5}};
    evaluation::AccuracyResult r = evaluation::evaluate_accuracy(ix(), p);
    ASSERT_TRUE(r.rate.count(0)) << "chairs have scenarios";
    EXPECT_GT(r.scenarios.at(0), 0);
    testing::expect_accuracy_counts_scenarios(ix(), p);
    EXPECT_NE(evaluation::accuracy_markdown(r, p).find("chairs+tables"), std::string::npos);
}

}  // namespace
}  // namespace s2d

namespace s2d {
namespace {

TEST(WholeObject, AModelsOwnDrawingFindsItFirstWithinItsGroup) {
    retrieval::WholeObjectIndex whole(ix());
    whole.hub_weight = 0.0;  // the plain cosine: 1 for the model's own drawing
    for (uint32_t m = 0; m < db().models.size(); m += 3) {
        const auto& h = whole.view_histograms(2)[m];
        ASSERT_FALSE(h.empty()) << db().models[m].name;
        std::vector<retrieval::ModelMatch> r = whole.rank(db().models[m].object_class, h, 2, 5);
        ASSERT_FALSE(r.empty());
        EXPECT_EQ(r[0].model, m) << db().models[m].name;
        EXPECT_NEAR(r[0].score, 1.0, 1e-9);
        for (const auto& x : r)
            EXPECT_EQ(database::class_group(db().models[x.model].object_class),
                      database::class_group(db().models[m].object_class));
    }
    EXPECT_THROW(whole.rank(database::ObjectClass::Chair, whole.view_histograms(0)[0], 99, 5), std::invalid_argument);
}

// A query that is not a stored drawing: a model drawn from the view next to the ranked one (in
// this small database's few views, tens of degrees away). The ranking is a scan's: the five
// scores are the plain cosines with each model's drawing, best first, and nothing of the class
// group left out scores above the fifth. (How well whole-object sketches find their models is
// measured on a full database with real sketches, s2d eval --sketches: docs/evaluation-results.md.
// On this 20-model database a neighbouring view's drawing comes first no more often than chance.)
TEST(WholeObject, ADrawingFromANeighbouringViewIsRankedAsAScanRanksIt) {
    retrieval::WholeObjectIndex whole(ix());
    whole.hub_weight = 0.0;
    const int view = 2, next = ix().nearby_views(view)[1];  // the view nearest view 2
    ASSERT_NE(next, view);
    int checked = 0;
    for (uint32_t m = 0; m < db().models.size(); ++m) {
        const index::SparseHistogram& h = whole.view_histograms(next)[m];
        if (h.empty() || h.words == whole.view_histograms(view)[m].words) continue;
        ++checked;
        const database::ObjectClass c = db().models[m].object_class;
        const std::vector<retrieval::ModelMatch> r = whole.rank(c, h, view, 5);
        ASSERT_FALSE(r.empty());
        std::set<uint32_t> ranked;
        for (size_t k = 0; k < r.size(); ++k) {
            EXPECT_NEAR(r[k].score, index::cosine_similarity(h, whole.view_histograms(view)[r[k].model]), 1e-9);
            if (k) {
                EXPECT_LE(r[k].score, r[k - 1].score);
            }
            ranked.insert(r[k].model);
        }
        for (uint32_t other = 0; other < db().models.size(); ++other) {
            if (ranked.count(other) ||
                database::class_group(db().models[other].object_class) != database::class_group(c))
                continue;
            EXPECT_LE(index::cosine_similarity(h, whole.view_histograms(view)[other]), r.back().score + 1e-9)
                << db().models[other].name << " was left out above the last ranked";
        }
    }
    EXPECT_GT(checked, int(db().models.size()) / 2);
}

// Hubness: a model's mean of its kHubNeighbours best cosines with its group's other models,
// taken off its score by hub_weight; the scores are ranked as before.
TEST(WholeObject, HubnessIsTheMeanOfTheBestCosinesAndComesOffTheScore) {
    retrieval::WholeObjectIndex whole(ix());
    const int view = 3;
    const auto& h = whole.view_histograms(view);
    const std::vector<double>& hubs = whole.hubness(view);
    ASSERT_EQ(hubs.size(), db().models.size());
    for (uint32_t m = 0; m < db().models.size(); ++m) {
        std::vector<double> cosines;
        for (uint32_t o = 0; o < db().models.size(); ++o)
            if (o != m && database::class_group(db().models[o].object_class) ==
                              database::class_group(db().models[m].object_class))
                cosines.push_back(index::cosine_similarity(h[m], h[o]));
        std::sort(cosines.rbegin(), cosines.rend());
        cosines.resize(std::min(cosines.size(), size_t(retrieval::WholeObjectIndex::kHubNeighbours)));
        double mean = 0.0;
        for (double c : cosines) mean += c / double(cosines.size());
        EXPECT_NEAR(hubs[m], cosines.empty() ? 0.0 : mean, 1e-12) << m;
        EXPECT_GE(hubs[m], 0.0);
        EXPECT_LE(hubs[m], 1.0);
    }
    const uint32_t m = 0;
    ASSERT_GT(whole.hub_weight, 0.0) << "the default corrects for hubs";
    const std::vector<retrieval::ModelMatch> r = whole.rank(db().models[m].object_class, h[m], view, 100);
    for (size_t i = 0; i < r.size(); ++i) {
        EXPECT_NEAR(r[i].score, index::cosine_similarity(h[m], h[r[i].model]) - whole.hub_weight * hubs[r[i].model],
                    1e-12);
        if (i) {
            EXPECT_GE(r[i - 1].score, r[i].score);
        }
    }
}

// The whole-model words of a view are kept on disk: a second index (as in the next process)
// reads them instead of drawing, with the same histograms; a damaged file is refused with its
// reason and drawn again; another database's identity never matches.
TEST(WholeObject, CachedViewsAreReadBackExactlyAndDamageIsRedrawn) {
    std::filesystem::path dir = testing::scratch_dir() / "whole-object-cache";
    std::filesystem::remove_all(dir);
    const int view = 5;
    retrieval::WholeObjectIndex first(ix(), dir);
    const std::vector<index::SparseHistogram> drawn = first.view_histograms(view);
    EXPECT_EQ(first.views_from_cache(), 0);
    EXPECT_TRUE(first.cache_problems().empty());
    const uint64_t identity = retrieval::whole_object_identity(ix());
    std::filesystem::path file = retrieval::whole_object_cache_file(dir, identity, view);
    ASSERT_TRUE(std::filesystem::exists(file));

    retrieval::WholeObjectIndex second(ix(), dir);
    const std::vector<index::SparseHistogram>& read = second.view_histograms(view);
    EXPECT_EQ(second.views_from_cache(), 1);
    ASSERT_EQ(read.size(), drawn.size());
    for (size_t m = 0; m < drawn.size(); ++m) {
        EXPECT_EQ(read[m].words, drawn[m].words) << m;
        EXPECT_EQ(read[m].weights, drawn[m].weights) << m;
    }

    std::string bytes = io::read_file(file);
    bytes[bytes.size() - 10] ^= 0x21;
    io::write_file_atomically(file, bytes);
    retrieval::WholeObjectIndex third(ix(), dir);
    third.view_histograms(view);
    EXPECT_EQ(third.views_from_cache(), 0);
    ASSERT_EQ(third.cache_problems().size(), 1u);
    EXPECT_NE(third.cache_problems()[0].find(file.string()), std::string::npos) << third.cache_problems()[0];
    EXPECT_NE(third.cache_problems()[0].find("drawn again"), std::string::npos) << third.cache_problems()[0];
    // Written again whole: the next index reads it.
    retrieval::WholeObjectIndex fourth(ix(), dir);
    fourth.view_histograms(view);
    EXPECT_EQ(fourth.views_from_cache(), 1);

    // Another identity (another database) does not read this file.
    retrieval::CachedWords other = retrieval::read_whole_object_words(file, identity ^ 1, view, db().models.size());
    EXPECT_FALSE(other.words);
    EXPECT_NE(other.problem.find("made for another database"), std::string::npos) << other.problem;
}

}  // namespace
}  // namespace s2d
