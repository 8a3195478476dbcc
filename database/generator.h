#pragma once
// The embedded default collection: a deterministic procedural generator of labelled part
// models in the six classes. One shape program per class (database/generator/<class>.cpp)
// builds each part from the modelling kit (lathes, sweeps, lofts, bevelled slabs) at real-world
// size, every part closed and wound outward, from design families taken from real typology: a
// Windsor chair's saddle seat, turned legs and spindle back; a pedestal table's round top; an
// airliner's swept wings with podded engines (docs/generator.md lists the families and their
// sources).
//
// Every model draws a family first; each part then follows the family's choice with
// probability `coherence` and picks any variant otherwise. The family and every part's variant
// are recorded, so evaluation can tell which parts belong together without the retrieval code.
#include <cstdint>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "engine/database/labels.h"
#include "engine/geometry/gltf_io.h"

namespace s2d::database {

struct GeneratedModel {
    ObjectClass object_class = ObjectClass::Chair;
    std::string name;                         // e.g. "generated/chair-0007"
    nlohmann::json style;                     // the family and every part's variant
    std::vector<geometry::NamedMesh> pieces;  // node names "label" or "label.side"; +y up, +z front, metres
};

struct GeneratorParams {
    uint64_t seed = 1;
    int count = 300;          // models in all, shared among the classes
    double coherence = 0.85;  // probability that a part follows its model's style family
};

// How many of `count` models each class gets (chairs most, as in the paper's collection).
std::vector<std::pair<ObjectClass, int>> class_shares(int count);

GeneratedModel generate_model(ObjectClass c, int index, const GeneratorParams& params);
std::vector<GeneratedModel> generate_collection(const GeneratorParams& params);

// The label of a generated node name ("legs.2" -> "legs").
std::string label_of_node(const std::string& node_name);

}  // namespace s2d::database
