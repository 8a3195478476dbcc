#pragma once
// A design session: a history of steps, each a small JSON object, and the state after each.
//
// Steps ("op" names the kind): class, view, label, stroke, erase_stroke, clear_sketch, lambda,
// top, choose (a candidate), suggestion (accept one), remove (a design part), replace (a design
// part and its mirror by a candidate, assembled where the old one was: one step, so one undo
// brings the old part back). Every step is
// recorded in a canonical form that says everything needed to apply it again (a chosen
// candidate also names the part it resolved to), so the state is a pure function of the
// database and the steps: a saved session is its steps, and loading replays them.
// Undo and redo move through the history without recomputing: the state after every step is
// kept. A new step after an undo drops the steps that could have been redone.
// The steps themselves are in steps.h, the file a session is saved in in session_file.h.
#include <filesystem>
#include <stdexcept>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/assembly/assemble.h"
#include "engine/retrieval/sketch_encoder.h"
#include "engine/session/session_error.h"
#include "engine/session/session_file.h"
#include "engine/session/session_state.h"

namespace s2d::session {

struct SessionOptions {
    assembly::AssemblyParams assembly;
    int suggestions = 5;
    retrieval::ContextScoring scoring;                   // how Eq. 1's context terms are read (retrieval.h)
    int nearby_views = retrieval::Query{}.nearby_views;  // views the sketch term takes the best of
    std::filesystem::path autosave;                      // written after every change when not empty
    // Leave the candidates to the caller (the studio retrieves off its UI thread): steps mark
    // the state retrieval_pending instead, and offer_candidates() fills it in.
    bool defer_retrieval = false;
};

class Session {
public:
    Session(const retrieval::RetrievalIndex& index, SessionOptions options = {});

    // Applies `step` and records it; returns the canonical form recorded. Throws SessionError
    // naming what is wrong with the step (the state is then unchanged).
    const nlohmann::json& apply(const nlohmann::json& step);
    bool undo();
    bool redo();
    bool can_undo() const { return cursor_ > 0; }
    bool can_redo() const { return cursor_ < steps_.size(); }

    const SessionState& state() const { return states_[cursor_]; }
    const std::vector<nlohmann::json>& steps() const { return steps_; }
    size_t cursor() const { return cursor_; }
    const retrieval::RetrievalIndex& index() const { return *index_; }
    // What the kept states hold (their meshes, strokes and candidate lists), in bytes: the
    // memory undo costs, which grows with every step.
    size_t history_bytes() const;
    const database::Database& db() const { return index_->db(); }

    // Eq. 1 for a state's sketch (thread-safe against the session: reads `s` and the index only,
    // with the session's one sketch encoder, so one caller at a time).
    std::vector<retrieval::Candidate> compute_candidates(const SessionState& s, double* ms = nullptr) const;
    // Fills in the candidates of the current state if it is still state `serial`; false (and
    // nothing changes) when the state has moved on.
    bool offer_candidates(uint64_t serial, std::vector<retrieval::Candidate> candidates, double ms);

    // The session file's text (canonical: the same session always gives the same bytes).
    std::string to_json_text() const;
    void save(const std::filesystem::path& path) const;
    // Replays a session file against this database. Throws SessionError.
    static Session load(const std::filesystem::path& path, const retrieval::RetrievalIndex& index,
                        SessionOptions options = {});
    // Recorded steps replayed on an index of the same models (a database that grew while it
    // was building: more parts with words, other TF-IDF weights), retrieving at every step as
    // when they were recorded, whatever options.defer_retrieval says; the cursor is kept.
    // Throws SessionError naming the step that no longer applies.
    static Session replay(const retrieval::RetrievalIndex& index, const std::vector<nlohmann::json>& steps,
                          size_t cursor, SessionOptions options = {});

private:
    SessionState execute(const SessionState& before, nlohmann::json& step) const;
    void refresh_candidates(SessionState& s) const;
    void autosave() const;

    const retrieval::RetrievalIndex* index_;
    SessionOptions options_;
    std::unique_ptr<retrieval::SketchEncoder> encoder_;
    std::vector<nlohmann::json> steps_;
    std::vector<SessionState> states_;  // states_[i]: after the first i steps
    size_t cursor_ = 0;
    mutable uint64_t serial_ = 0;
};

// The canvas view of a state.
assembly::CanvasView canvas_of(const SessionState& s);

// Parts of the design as retrieval context (the mirrored counterparts are R3's doing, not
// the user's choice, and are left out).
std::vector<retrieval::PartRef> placed_parts(const SessionState& s);

}  // namespace s2d::session
