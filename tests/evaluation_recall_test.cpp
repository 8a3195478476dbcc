// Part recall (engine/evaluation/part_recall.h) and the bootstrap intervals every evaluation
// table prints (engine/evaluation/bootstrap.h).
#include <gtest/gtest.h>
#include <omp.h>

#include <vector>

#include "engine/evaluation/bootstrap.h"
#include "engine/evaluation/part_recall.h"
#include "tests/support/small_views.h"

namespace s2d {
namespace {

TEST(Bootstrap, ConstantValuesHaveNoSpread) {
    const std::vector<double> v(25, 0.4);
    evaluation::MeanInterval m = evaluation::bootstrap_mean(v, 500, 3);
    EXPECT_DOUBLE_EQ(m.mean, 0.4);
    EXPECT_DOUBLE_EQ(m.low, 0.4);
    EXPECT_DOUBLE_EQ(m.high, 0.4);
    EXPECT_TRUE(m.excludes_zero());
}

TEST(Bootstrap, IntervalOfAFairCoinHoldsItsMeanAndNarrowsWithMoreValues) {
    std::vector<double> few, many;
    for (int i = 0; i < 20; ++i) few.push_back(i % 2);
    for (int i = 0; i < 2000; ++i) many.push_back(i % 2);
    const evaluation::MeanInterval a = evaluation::bootstrap_mean(few, 2000, 1),
                                   b = evaluation::bootstrap_mean(many, 2000, 1);
    EXPECT_DOUBLE_EQ(a.mean, 0.5);
    EXPECT_LT(a.low, 0.5);
    EXPECT_GT(a.high, 0.5);
    // A binomial mean's 95% interval is about +-1.96 sqrt(p(1-p)/n): 0.22 wide for 20, 0.044 for 2000.
    EXPECT_NEAR(a.high - a.low, 0.44, 0.12);
    EXPECT_NEAR(b.high - b.low, 0.044, 0.01);
    EXPECT_TRUE(a.excludes_zero()) << "values of 0 and 1 average above 0";
    const evaluation::MeanInterval none = evaluation::bootstrap_mean({}, 10, 1);
    EXPECT_EQ(none.mean, 0.0);
}

const database::Database& db() {
    static database::Database d = testing::small_generated_database(24);
    return d;
}

const retrieval::RetrievalIndex& ix() {
    static retrieval::RetrievalIndex i(db());
    return i;
}

evaluation::RecallParams small_params() {
    evaluation::RecallParams p;
    p.levels = {0.0f, 2.0f};
    p.parts_per_class = 8;
    p.views_per_part = 2;
    p.bootstrap_resamples = 200;
    return p;
}

// The experiment with small_params(), run once for the tests that read it (a run is seconds,
// and minutes under the sanitizers).
const evaluation::RecallResult& small_result() {
    static const evaluation::RecallResult r = evaluation::evaluate_recall(ix(), small_params());
    return r;
}

TEST(PartRecall, RanksAreOfThePartItselfWithTheContextModelHeldOut) {
    const evaluation::RecallResult& r = small_result();
    ASSERT_EQ(r.levels.size(), 2u);
    size_t found = 0, queries = 0;
    for (const evaluation::RecallLevel& level : r.levels)
        for (const evaluation::RecallQuery& q : level.queries) {
            ++queries;
            const database::Model& m = db().models[q.model];
            EXPECT_NE(q.context_model, q.model);
            EXPECT_EQ(db().models[q.context_model].object_class, m.object_class);
            EXPECT_NE(q.first_alone.model, q.context_model) << "the context model is held out";
            EXPECT_GE(q.rank_alone, 0);
            EXPECT_GE(q.rank_in_context, 0);
            if (q.rank_alone == 1) {
                // First is the part itself or its mirrored other side.
                EXPECT_EQ(q.first_alone.model, q.model);
                EXPECT_TRUE(int(q.first_alone.part) == int(q.part) ||
                            int(q.first_alone.part) == m.parts[q.part].counterpart);
            }
            found += q.rank_alone > 0;
        }
    EXPECT_GT(queries, 40u);
    EXPECT_GT(found, queries / 2) << "most sketches share a word with their part's drawing";
}

TEST(PartRecall, ExactTracesFindTheirPartAndRoughSketchesLessOften) {
    evaluation::RecallParams p = small_params();
    p.canvas_at_views = true;  // the small database's 6 views are 60 degrees apart
    const evaluation::RecallResult r = evaluation::evaluate_recall(ix(), p);
    double rr[2] = {0.0, 0.0};
    size_t n[2] = {0, 0};
    for (size_t l = 0; l < 2; ++l)
        for (const evaluation::RecallQuery& q : r.levels[l].queries) {
            rr[l] += q.rank_alone > 0 ? 1.0 / q.rank_alone : 0.0;
            ++n[l];
        }
    const double exact = rr[0] / double(n[0]), rough = rr[1] / double(n[1]);
    // A trace of a part's own drawing from its own view comes first most of the time (what is
    // left: near twins in the generated families, and the trace's own pixels). From canvases
    // between the views it is not a trace of any drawing the database holds.
    EXPECT_GT(exact, 0.8);
    const evaluation::RecallResult& between = small_result();  // canvases between the views
    double rr_between = 0.0;
    for (const evaluation::RecallQuery& q : between.levels[0].queries)
        rr_between += q.rank_alone > 0 ? 1.0 / q.rank_alone : 0.0;
    EXPECT_LT(rr_between / double(between.levels[0].queries.size()), exact);
    EXPECT_LT(rough, exact) << "noise 2 sketches are further from their drawings";
    const auto summary = evaluation::summarise_recall(r, p);
    EXPECT_EQ(summary.size(), 6u) << "every class";
    for (const auto& [c, levels] : summary)
        for (const evaluation::RecallSummary& s : levels) {
            EXPECT_LE(s.at1.mean, s.at10.mean);
            EXPECT_LE(s.at1.mean, s.mrr.mean + 1e-12);
            EXPECT_LE(s.mrr.mean, s.at10.mean + 1e-12 + 0.1);  // 1/rank past 10 adds at most 0.1 a query
            EXPECT_NEAR(s.at1_gain.mean, s.at1_context.mean - s.at1.mean, 1e-12);
        }
    const std::string table = evaluation::recall_markdown(r, p);
    EXPECT_NE(table.find("| chair | 0.0 |"), std::string::npos);
    EXPECT_NE(table.find("| lamp | 2.0 |"), std::string::npos);
}

TEST(PartRecall, TheSameOnOneThreadAsOnSeveral) {
    evaluation::RecallParams p = small_params();
    p.parts_per_class = 3;
    const int threads = omp_get_max_threads();
    omp_set_num_threads(1);
    const evaluation::RecallResult one = evaluation::evaluate_recall(ix(), p);
    omp_set_num_threads(std::max(2, threads));
    const evaluation::RecallResult several = evaluation::evaluate_recall(ix(), p);
    omp_set_num_threads(threads);
    ASSERT_EQ(one.levels.size(), several.levels.size());
    for (size_t l = 0; l < one.levels.size(); ++l) {
        ASSERT_EQ(one.levels[l].queries.size(), several.levels[l].queries.size());
        for (size_t i = 0; i < one.levels[l].queries.size(); ++i) {
            EXPECT_EQ(one.levels[l].queries[i].rank_alone, several.levels[l].queries[i].rank_alone);
            EXPECT_EQ(one.levels[l].queries[i].rank_in_context, several.levels[l].queries[i].rank_in_context);
        }
    }
}

TEST(PartRecall, GalleryShowsThreeDrawingsPerSketch) {
    const evaluation::RecallParams p = small_params();
    const evaluation::RecallResult& r = small_result();
    const image::Image8 g = evaluation::recall_gallery(ix(), r, p, 1, 1);
    EXPECT_EQ(g.width, 3 * 160);
    EXPECT_EQ(g.height, 28 + 6 * 160) << "a header and a row for each of the six classes";
    EXPECT_THROW(evaluation::recall_gallery(ix(), r, p, 3, 1), std::invalid_argument);
}

}  // namespace
}  // namespace s2d
