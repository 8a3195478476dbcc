#pragma once
// How a data set's own part names map onto the project's labels: the Labeled PSB's names
// (the default for every source but COSEG), and mapping files a user gives per source.
#include <filesystem>
#include <map>
#include <optional>
#include <string>

#include "engine/database/labels.h"

namespace s2d::database {

// A data set's label names -> the project's labels, per class.
struct LabelMapping {
    std::map<ObjectClass, std::map<std::string, std::string>> by_class;
    // The project label of `source` in class `c`, or nullopt when the mapping has none.
    std::optional<std::string> map(ObjectClass c, const std::string& source) const;
};

// The Labeled PSB's names (support, backsupport, leg, arm, body, wing, stabilizer, ...).
LabelMapping labeled_psb_mapping();

// A mapping file: {"chair": {"support": "seat", ...}, ...}; throws naming the file and entry.
LabelMapping read_label_mapping(const std::filesystem::path& path);

}  // namespace s2d::database
