// The studio's retrieval worker (ui/studio/retrieval_worker): while the UI thread goes on
// sketching, the worker answers the newest request; an answer for a state the session has
// left is refused and asked again, and the candidates that land are the ones the session would
// compute itself. Also what ThreadSanitizer runs (label "threads").
#include <chrono>
#include <thread>

#include <gtest/gtest.h>

#include "tests/support/small_views.h"
#include "ui/studio/retrieval_worker.h"

namespace s2d::studio {
namespace {

using nlohmann::json;

json stroke(float x0, float y0, float dx) {
    json points = json::array();
    for (int k = 0; k < 12; ++k) points.push_back({x0 + dx * float(k), y0 + 6.0f * float(k % 3)});
    return {{"op", "stroke"}, {"points", points}};
}

TEST(RetrievalWorker, AnswersTheNewestStateWhileTheSketchGoesOn) {
    const database::Database db = testing::small_generated_database(12);
    const retrieval::RetrievalIndex index(db);
    session::SessionOptions options;
    options.defer_retrieval = true;  // as the studio: the worker retrieves
    session::Session s(index, options);
    s.apply({{"op", "class"}, {"class", "chair"}});
    s.apply({{"op", "label"}, {"label", "seat"}});
    RetrievalWorker worker(s);
    size_t refused = 0, offered = 0;
    auto poll = [&] {
        if (std::optional<RetrievalResult> r = worker.take_result()) {
            if (s.offer_candidates(r->serial, std::move(r->candidates), r->ms))
                ++offered;
            else if (++refused; s.state().retrieval_pending)
                worker.request(s.state());
        }
    };
    // Strokes come faster than retrieval answers: most answers are for states already left.
    for (int i = 0; i < 8; ++i) {
        s.apply(stroke(150.0f + 10.0f * float(i), 200.0f + 15.0f * float(i), 14.0f));
        if (s.state().retrieval_pending) worker.request(s.state());
        poll();
    }
    const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
    while (s.state().retrieval_pending && std::chrono::steady_clock::now() < deadline) {
        poll();
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    }
    ASSERT_FALSE(s.state().retrieval_pending) << "no answer for the newest state";
    EXPECT_GE(offered, 1u);
    ASSERT_FALSE(s.state().candidates.empty());
    while (worker.busy())
        std::this_thread::sleep_for(std::chrono::milliseconds(2));  // one caller of the encoder at a time
    const std::vector<retrieval::Candidate> direct = s.compute_candidates(s.state());
    ASSERT_EQ(direct.size(), s.state().candidates.size());
    for (size_t i = 0; i < direct.size(); ++i) {
        EXPECT_EQ(direct[i].part.model, s.state().candidates[i].part.model) << "rank " << i;
        EXPECT_EQ(direct[i].part.part, s.state().candidates[i].part.part) << "rank " << i;
    }
    std::printf("%zu answers taken, %zu refused as stale\n", offered, refused);
}

}  // namespace
}  // namespace s2d::studio
