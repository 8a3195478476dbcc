#pragma once
// Retrieval off the UI thread ("search as you sketch"): the studio hands the worker the state
// to retrieve for; only the newest request is kept (a request still waiting when a newer one
// comes is dropped, and a result for a state the session has left is refused by
// Session::offer_candidates), so the canvas never waits for retrieval.
#include <condition_variable>
#include <mutex>
#include <optional>
#include <thread>

#include "engine/session/session.h"

namespace s2d::studio {

struct RetrievalResult {
    uint64_t serial = 0;
    std::vector<retrieval::Candidate> candidates;
    double ms = 0.0;
};

class RetrievalWorker {
public:
    explicit RetrievalWorker(const session::Session& session);
    ~RetrievalWorker();
    void request(const session::SessionState& state);
    std::optional<RetrievalResult> take_result();
    bool busy() const;

private:
    void run();
    const session::Session& session_;
    mutable std::mutex mutex_;
    std::condition_variable wake_;
    std::optional<session::SessionState> pending_;
    std::optional<RetrievalResult> result_;
    bool working_ = false;
    bool stop_ = false;
    std::thread thread_;
};

}  // namespace s2d::studio
