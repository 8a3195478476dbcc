#include "engine/session/session_file.h"

#include <cstdio>

#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"

namespace s2d::session {
namespace {

using nlohmann::json;

std::string hex64(uint64_t v) {
    char buf[17];
    std::snprintf(buf, sizeof buf, "%016llx", static_cast<unsigned long long>(v));
    return buf;
}

uint64_t text_checksum(const std::string& text) {
    return io::checksum(std::span<const uint8_t>(reinterpret_cast<const uint8_t*>(text.data()), text.size()));
}

}  // namespace

std::string database_fingerprint(const database::Database& db) {
    std::string all;
    for (const database::Model& m : db.models) {
        all += m.name;
        all += '\n';
        for (const database::Part& p : m.parts) all += p.label + ',';
        all += '\n';
    }
    return hex64(text_checksum(all));
}

std::string session_file_text(const database::Database& db, const std::vector<json>& steps, size_t cursor) {
    json file = {{"format", "s2d-session"},
                 {"version", kSessionFormatVersion},
                 {"database", {{"models", db.models.size()}, {"fingerprint", database_fingerprint(db)}}},
                 {"steps", steps},
                 {"cursor", cursor}};
    file["checksum"] = hex64(text_checksum(file.dump()));
    return file.dump(1) + "\n";
}

SessionError session_file_refused(const std::filesystem::path& path, const std::string& why) {
    std::string msg = path.string() + ": " + why;
    const std::filesystem::path backup = path.string() + ".autosave";
    if (path.extension() != ".autosave" && std::filesystem::exists(backup)) {
        try {
            const json a = io::read_json_file(backup);
            msg += "; its autosave " + backup.string() + " (" + std::to_string(a.value("steps", json::array()).size()) +
                   " steps) can be opened instead";
        } catch (const std::exception&) {
            msg += "; its autosave " + backup.string() + " is damaged too";
        }
    }
    return SessionError(msg);
}

SessionFile read_session_file(const std::filesystem::path& path) {
    json file;
    try {
        file = io::parse_json(io::read_text_file(path), path.string());
    } catch (const io::FileError& e) {
        // Unreadable or too large: said as it is; not JSON: damaged, and the autosave is offered.
        if (std::string(e.what()).find("not valid JSON") == std::string::npos) throw SessionError(e.what());
        throw session_file_refused(path, "damaged or truncated (not complete JSON)");
    }
    return session_file_from_json(file, path);
}

SessionFile session_file_from_json(const json& file, const std::filesystem::path& path) try {
    auto refuse = [&](const std::string& why) { return session_file_refused(path, why); };
    if (!file.is_object() || file.value("format", "") != "s2d-session") throw refuse("not an s2d session file");
    if (!file.contains("version") || !file["version"].is_number_integer()) throw refuse("has no format version");
    if (file["version"].get<int>() > kSessionFormatVersion)
        throw refuse("written by a newer s2d (session format " + std::to_string(file["version"].get<int>()) +
                     ", this one reads " + std::to_string(kSessionFormatVersion) + ")");
    const std::string stored = file.value("checksum", "");
    json body = file;
    body.erase("checksum");
    if (io::checksums_refuse() && stored != hex64(text_checksum(body.dump())))
        throw refuse("damaged (checksum mismatch)");
    if (!file.contains("steps") || !file["steps"].is_array()) throw refuse("has no steps");
    SessionFile out;
    out.steps = file.at("steps").get<std::vector<json>>();
    if (file.contains("cursor") && !file["cursor"].is_number_unsigned())
        throw refuse("its cursor is not a step number");
    out.cursor = file.contains("cursor") ? size_t(file["cursor"].get<uint64_t>()) : out.steps.size();
    if (out.cursor > out.steps.size()) throw refuse("its cursor is past its last step");
    if (file.contains("database") && file["database"].is_object())
        out.fingerprint = file["database"].value("fingerprint", "");
    return out;
} catch (const nlohmann::json::exception& e) {
    // A value of the wrong type where the checks above do not look (nlohmann's value() and
    // get() throw their own errors): refused like any other damage, naming the file.
    throw SessionError(path.string() + ": " + e.what());
}

}  // namespace s2d::session
