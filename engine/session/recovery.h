#pragma once
// Work a killed or crashed run left only in its autosave. A new run would overwrite the
// autosave at its first step, so before it starts, an autosave that holds more than the file
// the last run saved at its end is moved to a name of its own, and the run offers it.
#include <filesystem>
#include <optional>

namespace s2d::session {

struct RecoveredSession {
    std::filesystem::path path;  // where the unsaved session now is (a session file)
    size_t steps = 0;            // its steps (0 when it is damaged: kept all the same)
};

// `autosave`: the autosave a new run is about to write; `saved`: the file a run saves when it
// ends. Moves `autosave` to SAVED-STEM.recovered.json (-2, -3, ... when taken) in the same
// folder unless it is absent, empty of steps, or the same as `saved`; returns where it went.
std::optional<RecoveredSession> keep_unsaved_autosave(const std::filesystem::path& autosave,
                                                      const std::filesystem::path& saved);

}  // namespace s2d::session
