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
    for (const SourceRecord& s : m.sources)
        j["sources"].push_back({{"path", s.path}, {"kind", s.kind}, {"models", s.models}, {"details", s.details}});
    j["analysis"] = m.analysis;
    j["stage_seconds"] = m.stage_seconds;
    j["representatives"] = nlohmann::json::object();
    for (const auto& [c, name] : m.representatives) j["representatives"][class_name(c)] = name;
    j["styles"] = m.styles;
    if (!m.vocabularies.empty()) j["vocabularies"] = m.vocabularies;
    if (m.shard) {
        nlohmann::json places = nlohmann::json::array();
        for (const auto& [source, place] : m.shard->places) places.push_back({source, place});
        j["shard"] = {
            {"index", m.shard->index},           {"count", m.shard->count},   {"vocabularies", m.shard->vocabularies},
            {"collection", m.shard->collection}, {"listed", m.shard->listed}, {"places", places}};
    }
    return j;
}

BuildMeta meta_from_json(const nlohmann::json& j, const std::string& origin) {
    auto fail = [&](const std::string& field, const std::string& what) -> void {
        throw io::FileError(origin + ", section meta, " + field + ": " + what);
    };
    if (!j.is_object()) fail("(top level)", "not a JSON object");
    // Each field read on its own, so a wrong type names the field it is in.
    std::string field;
    auto get = [&]<typename T>(const nlohmann::json& from, const std::string& name, T fallback,
                               const char* label = nullptr) -> T {
        field = label ? label : name;
        auto it = from.find(name);
        return it == from.end() ? fallback : it->template get<T>();
    };
    BuildMeta m;
    try {
        m.created_by = get(j, "created_by", std::string());
        const nlohmann::json sources = get(j, "sources", nlohmann::json::array());
        if (!sources.is_array()) fail("sources", "not an array");
        for (const auto& s : sources) {
            if (!s.is_object()) fail("sources", "an entry is not an object");
            m.sources.push_back({get(s, "path", std::string(), "sources.path"),
                                 get(s, "kind", std::string(), "sources.kind"),
                                 get(s, "models", size_t(0), "sources.models"),
                                 get(s, "details", nlohmann::json::object(), "sources.details")});
        }
        m.analysis = get(j, "analysis", nlohmann::json::object());
        m.stage_seconds = get(j, "stage_seconds", std::map<std::string, double>{});
        const nlohmann::json representatives = get(j, "representatives", nlohmann::json::object());
        if (!representatives.is_object()) fail("representatives", "not an object");
        for (const auto& [name, model] : representatives.items()) {
            std::optional<ObjectClass> c = parse_class(name);
            if (!c) fail("representatives", "'" + name + "' is no class");
            field = "representatives." + name;
            m.representatives[*c] = model.get<std::string>();
        }
        m.styles = get(j, "styles", std::map<std::string, nlohmann::json>{});
        m.vocabularies = get(j, "vocabularies", std::string());
        if (auto shard = j.find("shard"); shard != j.end()) {
            if (!shard->is_object()) fail("shard", "not an object");
            ShardRecord r;
            r.index = get(*shard, "index", uint32_t(0), "shard.index");
            r.count = get(*shard, "count", uint32_t(0), "shard.count");
            if (r.count == 0 || r.index >= r.count)
                fail("shard",
                     "shard " + std::to_string(r.index) + " of " + std::to_string(r.count) + " does not exist");
            r.vocabularies = get(*shard, "vocabularies", std::string(), "shard.vocabularies");
            r.collection = get(*shard, "collection", std::string(), "shard.collection");
            r.listed = get(*shard, "listed", std::vector<size_t>{}, "shard.listed");
            field = "shard.places";
            for (const auto& p : get(*shard, "places", nlohmann::json::array(), "shard.places")) {
                if (!p.is_array() || p.size() != 2) fail("shard.places", "an entry is not a [source, place] pair");
                const auto source = p[0].get<uint32_t>();
                const auto place = p[1].get<size_t>();
                if (source >= r.listed.size() || place >= r.listed[source])
                    fail("shard.places", "a place outside the collection");
                r.places.emplace_back(source, place);
            }
            m.shard = std::move(r);
        }
    } catch (const nlohmann::json::exception& e) {
        fail(field, std::string("wrong type (") + e.what() + ")");
    }
    return m;
}

}  // namespace s2d::database
