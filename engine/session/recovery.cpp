#include "engine/session/recovery.h"

#include "engine/io/atomic_file.h"
#include "engine/io/json_file.h"

namespace s2d::session {

std::optional<RecoveredSession> keep_unsaved_autosave(const std::filesystem::path& autosave,
                                                      const std::filesystem::path& saved) {
    std::error_code ec;
    if (!std::filesystem::is_regular_file(autosave, ec)) return std::nullopt;
    RecoveredSession r;
    try {
        const std::string text = io::read_text_file(autosave);
        if (std::filesystem::is_regular_file(saved, ec) && io::read_text_file(saved) == text)
            return std::nullopt;  // it ended saved
        const nlohmann::json file = io::parse_json(text, autosave.string());
        if (file.is_object() && file.contains("steps") && file["steps"].is_array()) r.steps = file["steps"].size();
        if (r.steps == 0) return std::nullopt;  // nothing done yet: nothing to lose
    } catch (const std::exception&) {
        r.steps = 0;  // damaged: kept as it is, for whoever wants to look
    }
    const std::filesystem::path stem = saved.parent_path() / saved.stem();
    r.path = stem.string() + ".recovered.json";
    for (int n = 2; std::filesystem::exists(r.path, ec); ++n)
        r.path = stem.string() + ".recovered-" + std::to_string(n) + ".json";
    std::filesystem::rename(autosave, r.path, ec);
    if (ec)
        throw io::FileError(autosave.string() + ": cannot keep this unsaved session as " + r.path.string() + " (" +
                            ec.message() + ")");
    return r;
}

}  // namespace s2d::session
