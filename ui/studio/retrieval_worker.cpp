#include "ui/studio/retrieval_worker.h"

namespace s2d::studio {

RetrievalWorker::RetrievalWorker(const session::Session& session) : session_(session), thread_([this] { run(); }) {}

RetrievalWorker::~RetrievalWorker() {
    {
        std::lock_guard lock(mutex_);
        stop_ = true;
    }
    wake_.notify_all();
    thread_.join();
}

void RetrievalWorker::request(const session::SessionState& state) {
    // Only what retrieval reads: the design's meshes stay behind.
    session::SessionState s;
    s.has_class = state.has_class;
    s.object_class = state.object_class;
    s.azimuth = state.azimuth, s.elevation = state.elevation;
    s.label = state.label;
    s.sketch = state.sketch;
    s.lambda1 = state.lambda1, s.lambda2 = state.lambda2, s.top = state.top;
    s.serial = state.serial;
    for (const assembly::PlacedPart& p : state.design.parts) {
        assembly::PlacedPart light;
        light.source = p.source;
        light.mirror_of = p.mirror_of;
        light.label = p.label;
        s.design.parts.push_back(std::move(light));
    }
    {
        std::lock_guard lock(mutex_);
        pending_ = std::move(s);  // an older request still waiting is dropped
    }
    wake_.notify_one();
}

std::optional<RetrievalResult> RetrievalWorker::take_result() {
    std::lock_guard lock(mutex_);
    std::optional<RetrievalResult> r = std::move(result_);
    result_.reset();
    return r;
}

bool RetrievalWorker::busy() const {
    std::lock_guard lock(mutex_);
    return working_ || pending_.has_value();
}

void RetrievalWorker::run() {
    while (true) {
        session::SessionState job;
        {
            std::unique_lock lock(mutex_);
            wake_.wait(lock, [&] { return stop_ || pending_.has_value(); });
            if (stop_) return;
            job = std::move(*pending_);
            pending_.reset();
            working_ = true;
        }
        RetrievalResult r;
        r.serial = job.serial;
        r.candidates = session_.compute_candidates(job, &r.ms);
        std::lock_guard lock(mutex_);
        result_ = std::move(r);
        working_ = false;
    }
}

}  // namespace s2d::studio
