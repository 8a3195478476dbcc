#include "database/generator.h"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "database/generator/classes.h"

namespace s2d::database {

std::string label_of_node(const std::string& node_name) { return node_name.substr(0, node_name.find('.')); }

std::vector<std::pair<ObjectClass, int>> class_shares(int count) {
    // Chairs 30%, tables 20%, airplanes, vases and lamps 13% each, birds 11%.
    const std::pair<ObjectClass, double> shares[] = {{ObjectClass::Chair, 0.30},    {ObjectClass::Table, 0.20},
                                                     {ObjectClass::Airplane, 0.13}, {ObjectClass::Bird, 0.11},
                                                     {ObjectClass::Vase, 0.13},     {ObjectClass::Lamp, 0.13}};
    std::vector<std::pair<ObjectClass, int>> out;
    int given = 0;
    for (auto [c, s] : shares) {
        int n = std::max(1, int(std::lround(s * count)));
        out.push_back({c, n});
        given += n;
    }
    out[0].second += count - given;  // rounding goes to the chairs
    if (out[0].second < 1) out[0].second = 1;
    return out;
}

GeneratedModel generate_model(ObjectClass c, int index, const GeneratorParams& params) {
    shapes::Dice d(params.seed, c, index);
    GeneratedModel g;
    g.object_class = c;
    char name[64];
    std::snprintf(name, sizeof name, "generated/%s-%04d", class_name(c), index);
    g.name = name;
    switch (c) {
        case ObjectClass::Chair: shapes::chair(g, d, params.coherence); break;
        case ObjectClass::Table: shapes::table(g, d, params.coherence); break;
        case ObjectClass::Airplane: shapes::airplane(g, d, params.coherence); break;
        case ObjectClass::Bird: shapes::bird(g, d, params.coherence); break;
        case ObjectClass::Vase: shapes::vase(g, d, params.coherence); break;
        case ObjectClass::Lamp: shapes::lamp(g, d, params.coherence); break;
    }
    return g;
}

std::vector<GeneratedModel> generate_collection(const GeneratorParams& params) {
    std::vector<GeneratedModel> out;
    for (auto [c, n] : class_shares(params.count))
        for (int i = 0; i < n; ++i) out.push_back(generate_model(c, i, params));
    return out;
}

}  // namespace s2d::database
