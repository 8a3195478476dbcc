#pragma once
// The session's steps, one handler each in a table by name ("class", "stroke", "choose", ...;
// session.h lists them). A handler checks its step, changes the state it is given into the
// state after the step, and writes the step's canonical form: everything needed to apply it
// again (a chosen candidate also names the part it resolved to).
#include <functional>

#include <nlohmann/json.hpp>

#include "engine/session/session.h"

namespace s2d::session {

struct StepContext {
    const retrieval::RetrievalIndex& index;
    const SessionOptions& options;
    const nlohmann::json& step;  // as given
    nlohmann::json& canonical;   // as recorded; holds "op" on entry
    SessionState& state;         // the state before, made the state after
    // The candidates for the state's new sketch (or the state marked for deferred retrieval).
    std::function<void(SessionState&)> refresh_candidates;
    const database::Database& db() const { return index.db(); }
};

// Applies the step step["op"] names; throws SessionError for an unknown step or a bad one.
void execute_step(StepContext& c);

}  // namespace s2d::session
