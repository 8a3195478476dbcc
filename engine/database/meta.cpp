#include "engine/database/meta.h"

#include "engine/io/atomic_file.h"

namespace s2d::database {

std::optional<std::string> BuildMeta::representative(ObjectClass c) const {
    auto it = representatives.find(c);
    if (it == representatives.end()) return std::nullopt;
    return it->second;
}

const nlohmann::json* BuildMeta::style(const std::string& model) const {
    auto it = styles.find(model);
    return it == styles.end() ? nullptr : &it->second;
}

nlohmann::json meta_to_json(const BuildMeta& m) {
    nlohmann::json j = nlohmann::json::object();
    j["format"] = "s2d-database";
    j["created_by"] = m.created_by;
    j["sources"] = nlohmann::json::array();
    for (const SourceRecord& s : m.sources) j["sources"].push_back({{"path", s.path}, {"kind", s.kind}, {"models", s.models}, {"details", s.details}});
    j["analysis"] = m.analysis;
    j["stage_seconds"] = m.stage_seconds;
    j["representatives"] = nlohmann::json::object();
    for (const auto& [c, name] : m.representatives) j["representatives"][class_name(c)] = name;
    j["styles"] = m.styles;
    return j;
}

BuildMeta meta_from_json(const nlohmann::json& j, const std::string& origin) {
    auto fail = [&](const std::string& field, const std::string& what) -> void {
        throw io::FileError(origin + ", section meta, " + field + ": " + what);
    };
    if (!j.is_object()) fail("(top level)", "not a JSON object");
    BuildMeta m;
    try {
        m.created_by = j.value("created_by", "");
        const nlohmann::json sources = j.value("sources", nlohmann::json::array());
        for (const auto& s : sources) {
            if (!s.is_object()) fail("sources", "an entry is not an object");
            m.sources.push_back({s.value("path", ""), s.value("kind", ""), s.value("models", size_t(0)), s.value("details", nlohmann::json::object())});
        }
        m.analysis = j.value("analysis", nlohmann::json::object());
        m.stage_seconds = j.value("stage_seconds", std::map<std::string, double>{});
        const nlohmann::json representatives = j.value("representatives", nlohmann::json::object());
        for (const auto& [name, model] : representatives.items()) {
            std::optional<ObjectClass> c = parse_class(name);
            if (!c) fail("representatives", "'" + name + "' is no class");
            m.representatives[*c] = model.get<std::string>();
        }
        m.styles = j.value("styles", std::map<std::string, nlohmann::json>{});
    } catch (const nlohmann::json::exception& e) {
        fail("(a field)", std::string("wrong type (") + e.what() + ")");
    }
    return m;
}

}  // namespace s2d::database
