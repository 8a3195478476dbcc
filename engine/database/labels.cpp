#include "engine/database/labels.h"

#include <algorithm>
#include <stdexcept>

namespace s2d::database {

const char* class_name(ObjectClass c) {
    switch (c) {
        case ObjectClass::Chair: return "chair";
        case ObjectClass::Table: return "table";
        case ObjectClass::Airplane: return "airplane";
        case ObjectClass::Bird: return "bird";
        case ObjectClass::Vase: return "vase";
        case ObjectClass::Lamp: return "lamp";
    }
    return "?";
}

std::optional<ObjectClass> parse_class(std::string_view name) {
    std::string lower(name);
    std::transform(lower.begin(), lower.end(), lower.begin(), [](unsigned char ch) { return char(std::tolower(ch)); });
    for (ObjectClass c : kAllClasses)
        if (lower == class_name(c)) return c;
    return std::nullopt;
}

int class_group(ObjectClass c) {
    switch (c) {
        case ObjectClass::Chair:
        case ObjectClass::Table: return 0;
        case ObjectClass::Airplane:
        case ObjectClass::Bird: return 1;
        case ObjectClass::Vase: return 2;
        case ObjectClass::Lamp: return 3;
    }
    return -1;
}

const char* class_group_name(int group) {
    static const char* names[] = {"chairs+tables", "airplanes+birds", "vases", "lamps"};
    return group >= 0 && group < 4 ? names[group] : "?";
}

const std::vector<std::string>& class_labels(ObjectClass c) {
    static const std::map<ObjectClass, std::vector<std::string>> labels = {
        {ObjectClass::Chair, {"seat", "back", "legs", "armrest"}},
        {ObjectClass::Table, {"top", "legs"}},
        {ObjectClass::Airplane, {"fuselage", "wings", "horizontal_tail", "vertical_tail", "engines"}},
        {ObjectClass::Bird, {"body", "head", "wings", "tail", "legs"}},
        {ObjectClass::Vase, {"body", "neck", "handle", "base", "spout"}},
        {ObjectClass::Lamp, {"shade", "pole", "base"}},
    };
    return labels.at(c);
}

bool labels_compatible(std::string_view wanted, std::string_view candidate) {
    if (wanted == candidate) return true;
    // Chairs and tables: a table top can serve as a seat (the paper's example) and back again.
    auto pair = [&](std::string_view a, std::string_view b) {
        return (wanted == a && candidate == b) || (wanted == b && candidate == a);
    };
    return pair("seat", "top");
}

}  // namespace s2d::database
