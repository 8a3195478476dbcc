#pragma once
// What a database says about how it was made: which s2d built it from which sources, how long
// each stage took, the class representatives and, for a generated collection, every model's
// style (the generator's truth, for evaluation). Named fields; the .s2db "meta" section is
// their JSON form, written and read only by meta_to_json / meta_from_json. The parameters
// that decide the matching data are not here: the views section stores them whole.
#include <map>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/database/labels.h"

namespace s2d::database {

struct SourceRecord {
    std::string path;  // as given (empty for the generator)
    std::string kind;  // "labeled-psb", "coseg", "obj-folder", "gltf-folder", "generator"
    size_t models = 0;
    nlohmann::json details = nlohmann::json::object();  // kind-specific: the generator's seed and count
    bool operator==(const SourceRecord&) const = default;
};

// What a shard of a sharded build (database/shards.h) is: which of how many, the vocabulary set
// it was described with and the collection it is a shard of (XXH3s, in hex), and where each of
// its models lies in that collection (its source, and its place in the source's order).
struct ShardRecord {
    uint32_t index = 0, count = 1;
    std::string vocabularies;
    std::string collection;
    std::vector<size_t> listed;                       // models per source, in the whole collection
    std::vector<std::pair<uint32_t, size_t>> places;  // per model: (source, place)
    bool operator==(const ShardRecord&) const = default;
};

struct BuildMeta {
    std::string created_by;  // "s2d 0.5.0"
    std::vector<SourceRecord> sources;
    nlohmann::json analysis = nlohmann::json::object();  // the analysis parameters used
    std::map<std::string, double> stage_seconds;         // "import_and_analysis", "light_fields", "views"
    std::map<ObjectClass, std::string> representatives;  // the light-field centre of each class
    std::map<std::string, nlohmann::json> styles;        // by model name (generated collections only)
    std::string vocabularies;          // XXH3 of the vocabulary set described with (empty: trained here)
    std::optional<ShardRecord> shard;  // set in a shard of a sharded build only

    std::optional<std::string> representative(ObjectClass c) const;
    bool has_styles() const { return !styles.empty(); }
    // The style of a model, or nullptr when the database does not know it.
    const nlohmann::json* style(const std::string& model) const;

    bool operator==(const BuildMeta&) const = default;
};

nlohmann::json meta_to_json(const BuildMeta& meta);
// Throws io::FileError naming `origin` and the field when a field has the wrong type.
BuildMeta meta_from_json(const nlohmann::json& json, const std::string& origin);

}  // namespace s2d::database
