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

struct BuildMeta {
    std::string created_by;                        // "s2d 0.5.0"
    std::vector<SourceRecord> sources;
    nlohmann::json analysis = nlohmann::json::object();  // the analysis parameters used
    std::map<std::string, double> stage_seconds;   // "import_and_analysis", "light_fields", "views"
    std::map<ObjectClass, std::string> representatives;  // the light-field centre of each class
    std::map<std::string, nlohmann::json> styles;  // by model name (generated collections only)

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
