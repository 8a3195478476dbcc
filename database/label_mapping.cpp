#include "database/label_mapping.h"

#include <algorithm>
#include <stdexcept>

#include <nlohmann/json.hpp>

#include "engine/io/json_file.h"

namespace s2d::database {

std::optional<std::string> LabelMapping::map(ObjectClass c, const std::string& source) const {
    auto it = by_class.find(c);
    if (it == by_class.end()) return std::nullopt;
    auto jt = it->second.find(source);
    if (jt == it->second.end()) return std::nullopt;
    return jt->second;
}

LabelMapping labeled_psb_mapping() {
    LabelMapping m;
    m.by_class[ObjectClass::Chair] = {
        {"support", "seat"}, {"backsupport", "back"}, {"leg", "legs"}, {"arm", "armrest"}};
    m.by_class[ObjectClass::Table] = {{"support", "top"}, {"leg", "legs"}};
    m.by_class[ObjectClass::Airplane] = {{"body", "fuselage"},
                                         {"wing", "wings"},
                                         {"stabilizer", "horizontal_tail"},
                                         {"rudder", "vertical_tail"},
                                         {"engine", "engines"}};
    m.by_class[ObjectClass::Bird] = {
        {"body", "body"}, {"head", "head"}, {"wing", "wings"}, {"tail", "tail"}, {"leg", "legs"}};
    m.by_class[ObjectClass::Vase] = {
        {"body", "body"}, {"top", "neck"}, {"handle", "handle"}, {"base", "base"}, {"spout", "spout"}};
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
        if (!entries.is_object())
            throw std::runtime_error(name + ": class '" + cls + "' must map source labels to labels");
        for (auto& [source, target] : entries.items()) {
            if (!target.is_string())
                throw std::runtime_error(name + ": " + cls + "." + source + " must be a label name");
            std::string t = target.get<std::string>();
            const auto& allowed = class_labels(*c);
            if (std::find(allowed.begin(), allowed.end(), t) == allowed.end())
                throw std::runtime_error(name + ": " + cls + "." + source + " maps to '" + t + "', which is no " + cls +
                                         " label");
            m.by_class[*c][source] = t;
        }
    }
    return m;
}

}  // namespace s2d::database
