#pragma once
// Object classes and the project's part labels (the paper's semantic categories), and how labels
// of different classes stand in for each other. How a data set's own labels map onto them is
// the offline build's business (database/label_mapping.h).
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::database {

enum class ObjectClass { Chair, Table, Airplane, Bird, Vase, Lamp };
inline constexpr ObjectClass kAllClasses[] = {ObjectClass::Chair, ObjectClass::Table, ObjectClass::Airplane,
                                              ObjectClass::Bird,  ObjectClass::Vase,  ObjectClass::Lamp};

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

}  // namespace s2d::database
