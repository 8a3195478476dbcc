#include "database/labels.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/io/json_file.h"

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

std::optional<std::string> LabelMapping::map(ObjectClass c, const std::string& source) const {
    auto it = by_class.find(c);
    if (it == by_class.end()) return std::nullopt;
    auto jt = it->second.find(source);
    if (jt == it->second.end()) return std::nullopt;
    return jt->second;
}

LabelMapping labeled_psb_mapping() {
    LabelMapping m;
    m.by_class[ObjectClass::Chair] = {{"support", "seat"}, {"backsupport", "back"}, {"leg", "legs"}, {"arm", "armrest"}};
    m.by_class[ObjectClass::Table] = {{"support", "top"}, {"leg", "legs"}};
    m.by_class[ObjectClass::Airplane] = {{"body", "fuselage"},
                                         {"wing", "wings"},
                                         {"stabilizer", "horizontal_tail"},
                                         {"rudder", "vertical_tail"},
                                         {"engine", "engines"}};
    m.by_class[ObjectClass::Bird] = {{"body", "body"}, {"head", "head"}, {"wing", "wings"}, {"tail", "tail"}, {"leg", "legs"}};
    m.by_class[ObjectClass::Vase] = {{"body", "body"}, {"top", "neck"}, {"handle", "handle"}, {"base", "base"}, {"spout", "spout"}};
    return m;
}

LabelMapping read_label_mapping(const std::filesystem::path& path) {
    const std::string name = path.string();
    nlohmann::json j = io::read_json_file(path);
    if (!j.is_object()) throw std::runtime_error(name + ": expected an object of classes");
    LabelMapping m;
    for (auto& [cls, entries] : j.items()) {
        auto c = parse_class(cls);
        if (!c) throw std::runtime_error(name + ": unknown class '" + cls + "'");
        if (!entries.is_object()) throw std::runtime_error(name + ": class '" + cls + "' must map source labels to labels");
        for (auto& [source, target] : entries.items()) {
            if (!target.is_string()) throw std::runtime_error(name + ": " + cls + "." + source + " must be a label name");
            std::string t = target.get<std::string>();
            const auto& allowed = class_labels(*c);
            if (std::find(allowed.begin(), allowed.end(), t) == allowed.end())
                throw std::runtime_error(name + ": " + cls + "." + source + " maps to '" + t + "', which is no " + cls + " label");
            m.by_class[*c][source] = t;
        }
    }
    return m;
}

}  // namespace s2d::database
