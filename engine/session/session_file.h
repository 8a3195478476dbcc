#pragma once
// Session files: a session's steps and cursor on disk, and the one reader of them (Session::load
// and design scripts both read through it, so both refuse the same files).
//
// File (JSON, written atomically): {"format": "s2d-session", "version": 1, "database":
// {"models": N, "fingerprint": HEX}, "steps": [...], "cursor": K, "checksum": HEX} where the
// checksum is XXH3-64 of the file's canonical JSON without it. A damaged, truncated, newer or
// foreign-database file is refused with a message saying which; if an autosave of the same
// session exists (FILE.autosave) the message offers it.
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/database/store.h"
#include "engine/session/session_error.h"

namespace s2d::session {

inline constexpr int kSessionFormatVersion = 1;

struct SessionFile {
    std::vector<nlohmann::json> steps;
    size_t cursor = 0;        // steps from here on are undone (redo brings them back)
    std::string fingerprint;  // of the database the session was made with
};

// The file's text (canonical: the same steps and cursor always give the same bytes).
std::string session_file_text(const database::Database& db, const std::vector<nlohmann::json>& steps, size_t cursor);

// Reads and checks a session file: format, version, checksum, steps, a cursor within them.
// Throws SessionError (session_file_refused's message).
SessionFile read_session_file(const std::filesystem::path& path);
// The same checks on a file already parsed (a design script that turned out to be a session
// file); `path` names it in errors.
SessionFile session_file_from_json(const nlohmann::json& file, const std::filesystem::path& path);

// "PATH: WHY", offering PATH.autosave when there is one (and saying when it is damaged too).
SessionError session_file_refused(const std::filesystem::path& path, const std::string& why);

// A stamp of the database's models (names and part labels), so a session is replayed only
// against the database it was made with.
std::string database_fingerprint(const database::Database& db);

}  // namespace s2d::session
