#include "engine/database/model.h"

namespace s2d::database {

std::vector<int> Model::parts_labelled(const std::string& label) const {
    std::vector<int> out;
    for (size_t i = 0; i < parts.size(); ++i)
        if (parts[i].label == label) out.push_back(int(i));
    return out;
}

std::vector<int> Model::neighbours(int part) const {
    std::vector<int> out;
    for (const Contact& c : contacts) {
        if (c.a == part) out.push_back(c.b);
        if (c.b == part) out.push_back(c.a);
    }
    return out;
}

}  // namespace s2d::database
