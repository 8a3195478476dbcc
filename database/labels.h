#pragma once
// Object classes and the project's part labels (the paper's semantic categories), how labels
// of different classes stand in for each other, and how a data set's own labels map onto
// them.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::database {

enum class ObjectClass { Chair, Table, Airplane, Bird, Vase, Lamp };
inline constexpr ObjectClass kAllClasses[] = {ObjectClass::Chair, ObjectClass::Table, ObjectClass::Airplane,
                                              ObjectClass::Bird, ObjectClass::Vase, ObjectClass::Lamp};

const char* class_name(ObjectClass c);  // "chair", "table", ...
std::optional<ObjectClass> parse_class(std::string_view name);

// The paper's subsets that share parts: chairs+tables, airplanes+birds, vases, lamps.
int class_group(ObjectClass c);
const char* class_group_name(int group);

// The labels of a class, e.g. chair: seat, back, legs, armrest.
const std::vector<std::string>& class_labels(ObjectClass c);

// Whether a part labelled `candidate` may fill a slot labelled `wanted`: the same label, or a
// pair the paper lets stand in for each other (a table top for a seat and back again).
bool labels_compatible(std::string_view wanted, std::string_view candidate);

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
