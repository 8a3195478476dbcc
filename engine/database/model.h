#pragma once
// The part database's data model (paper, section "Preprocessing"): class -> model -> parts.
// Every model is in the common frame of its class: +y up, +z front, +x to the model's right,
// centred on its bounding box and scaled to a unit bounding-box diagonal, so relations read off
// one model (OBB insertion ratios, contacts, symmetry) compare across models.
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/labels.h"
#include "engine/geometry/mesh.h"
#include "engine/geometry/obb.h"
#include "engine/geometry/symmetry.h"

namespace s2d::database {

// One connected component of a part (a single leg of the four).
struct Piece {
    std::vector<uint32_t> faces;  // into the part's mesh
};

// The unit that is retrieved and placed: all pieces of one label in a model, except that the
// two sides of a mirrored pair (two armrests, two wings) are a part each.
struct Part {
    std::string label;
    geometry::Mesh mesh;  // in the model's frame
    std::vector<Piece> pieces;
    geometry::Obb obb;
    int counterpart = -1;                // the mirrored other side (rule R3), or -1
    bool self_symmetric = false;         // symmetric about the model's global plane (rule R2)
    std::vector<uint32_t> source_faces;  // the faces of the source mesh it was cut from (when cut)
    std::vector<float> d2;               // D2 shape distribution (Osada 2002), for suggestion clustering
};

// Where two parts touch or nearly touch.
struct Contact {
    int a = -1, b = -1;             // part indices, a < b
    std::vector<glm::vec3> points;  // representative contact points, in the model's frame
};

struct Model {
    std::string name;    // e.g. "psb/Chair/101"
    std::string source;  // the file it came from
    ObjectClass object_class = ObjectClass::Chair;
    std::vector<Part> parts;
    std::vector<Contact> contacts;
    geometry::SymmetryResult symmetry;  // global reflection plane
    glm::mat3 orientation{1.0f};        // source frame -> model frame (before centring and scaling)
    float scale = 1.0f;                 // source units -> model units

    std::vector<int> parts_labelled(const std::string& label) const;
    // Part indices adjacent to `part` (sharing a contact).
    std::vector<int> neighbours(int part) const;
};

}  // namespace s2d::database
