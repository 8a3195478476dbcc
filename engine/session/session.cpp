#include "engine/session/session.h"

#include <chrono>
#include <cmath>
#include <cstdio>

#include "engine/assembly/fit.h"
#include "engine/contours/view_sphere.h"
#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"
#include "engine/session/session_file.h"
#include "engine/session/steps.h"

namespace s2d::session {
namespace {

using nlohmann::json;

}  // namespace

assembly::CanvasView canvas_of(const SessionState& s) {
    return assembly::canvas_view(s.azimuth, s.elevation, kCanvasSize);
}

std::vector<retrieval::PartRef> placed_parts(const SessionState& s) {
    std::vector<retrieval::PartRef> out;
    for (const assembly::PlacedPart& p : s.design.parts)
        if (p.mirror_of < 0) out.push_back({p.source.model, p.source.part});
    return out;
}

Session::Session(const retrieval::RetrievalIndex& index, SessionOptions options)
    : index_(&index), options_(std::move(options)), encoder_(std::make_unique<retrieval::SketchEncoder>(index)) {
    SessionState initial;
    initial.sketch.canvas_width = initial.sketch.canvas_height = kCanvasSize;
    states_.push_back(std::move(initial));
}

void Session::refresh_candidates(SessionState& s) const {
    s.candidates.clear();
    if (options_.defer_retrieval) {
        s.retrieval_pending = s.has_class && !s.label.empty() && !s.sketch.strokes.empty();
        return;
    }
    std::vector<retrieval::Candidate> c = compute_candidates(s, &s.last_retrieval_ms);
    s.candidates = std::move(c);
}

std::vector<retrieval::Candidate> Session::compute_candidates(const SessionState& s, double* ms) const {
    if (!s.has_class || s.label.empty() || s.sketch.strokes.empty()) return {};
    auto t0 = std::chrono::steady_clock::now();
    retrieval::QuerySettings settings;
    settings.lambda1 = s.lambda1, settings.lambda2 = s.lambda2, settings.top = s.top;
    settings.nearby_views = options_.nearby_views;
    settings.scoring = options_.scoring;
    const retrieval::Query q = retrieval::canvas_query(*index_, s.object_class, s.label, encoder_->encode(s.sketch),
                                                       canvas_of(s).frame.toward_camera, placed_parts(s), settings);
    std::vector<retrieval::Candidate> out;
    if (!q.sketch.empty()) out = retrieval::retrieve(*index_, q);
    if (ms) *ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return out;
}

bool Session::offer_candidates(uint64_t serial, std::vector<retrieval::Candidate> candidates, double ms) {
    SessionState& s = states_[cursor_];
    if (s.serial != serial || !s.retrieval_pending) return false;  // the state moved on: stale
    s.candidates = std::move(candidates);
    s.retrieval_pending = false;
    s.last_retrieval_ms = ms;
    return true;
}

SessionState Session::execute(const SessionState& before, json& step) const {
    SessionState after = before;
    after.serial = ++serial_;
    after.retrieval_pending = false;
    json canonical;
    StepContext c{*index_, options_, step, canonical, after, [this](SessionState& s) { refresh_candidates(s); }};
    execute_step(c);
    step = std::move(canonical);
    return after;
}

const json& Session::apply(const json& step) {
    json recorded = step;
    SessionState next;
    try {
        next = execute(state(), recorded);
    } catch (const nlohmann::json::exception& e) {
        // A field of the wrong type that execute's own checks do not look at: a refused step,
        // not an error of another kind (found by fuzzing design scripts).
        throw SessionError(std::string("a field of the wrong type (") + e.what() + ")");
    }
    steps_.resize(cursor_);
    states_.resize(cursor_ + 1);
    steps_.push_back(std::move(recorded));
    states_.push_back(std::move(next));
    ++cursor_;
    autosave();
    return steps_.back();
}

bool Session::undo() {
    if (!can_undo()) return false;
    --cursor_;
    autosave();
    return true;
}

bool Session::redo() {
    if (!can_redo()) return false;
    ++cursor_;
    autosave();
    return true;
}

std::string Session::to_json_text() const { return session_file_text(db(), steps_, cursor_); }

void Session::save(const std::filesystem::path& path) const { io::write_file_atomically(path, to_json_text()); }

void Session::autosave() const {
    if (!options_.autosave.empty()) save(options_.autosave);
}

Session Session::load(const std::filesystem::path& path, const retrieval::RetrievalIndex& index,
                      SessionOptions options) {
    const SessionFile file = read_session_file(path);
    if (file.fingerprint != database_fingerprint(index.db()))
        throw session_file_refused(path, "made with another database (fingerprints differ)");
    Session s(index, options);
    s.options_.autosave.clear();  // replaying must not overwrite the autosave it may be offered
    for (size_t i = 0; i < file.steps.size(); ++i) {
        try {
            s.apply(file.steps[i]);
        } catch (const std::exception& e) {
            throw session_file_refused(path, "step " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    s.cursor_ = file.cursor;
    s.options_.autosave = options.autosave;
    return s;
}

Session Session::replay(const retrieval::RetrievalIndex& index, const std::vector<json>& steps, size_t cursor,
                        SessionOptions options) {
    if (cursor > steps.size()) throw SessionError("the cursor is past the last step");
    const SessionOptions wanted = options;
    options.autosave.clear();  // nothing is written while replaying
    options.defer_retrieval = false;
    Session s(index, options);
    for (size_t i = 0; i < steps.size(); ++i) {
        try {
            s.apply(steps[i]);
        } catch (const std::exception& e) {
            throw SessionError("step " + std::to_string(i + 1) + ": " + e.what());
        }
    }
    s.cursor_ = cursor;
    s.options_ = wanted;
    return s;
}

size_t Session::history_bytes() const {
    size_t bytes = 0;
    for (const SessionState& s : states_) {
        for (const assembly::PlacedPart& p : s.design.parts)
            bytes += p.mesh.positions.capacity() * sizeof(glm::vec3) + p.mesh.faces.capacity() * sizeof(glm::uvec3) +
                     sizeof p;
        for (const features::Stroke& st : s.sketch.strokes) bytes += st.points.capacity() * sizeof(st.points[0]);
        bytes += s.candidates.capacity() * sizeof(retrieval::Candidate) +
                 s.suggestions.capacity() * sizeof(retrieval::PartRef) + sizeof s;
    }
    return bytes;
}

}  // namespace s2d::session
