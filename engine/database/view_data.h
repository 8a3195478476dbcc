#pragma once
// The matching data of a database (paper, "Preprocessing" and "Part retrieval"), as the online
// side reads it: the parameters every drawing was described with (stored whole, so a sketch is
// described exactly as the parts were), the common view of every label, the three
// vocabularies, and every part's words per drawing. The offline build that makes it is
// database/view_build.
#include <array>
#include <cstdint>
#include <map>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "engine/database/model.h"
#include "engine/features/describe.h"
#include "engine/io/byte_stream.h"

namespace s2d::database {

struct ViewBuildParams {
    int views = 169;                    // view-sphere directions per part
    features::DescribeParams describe;  // how each drawing becomes words
    int vocabulary_words = 2500;
    size_t vocabulary_samples = 1000000;  // features sampled to train each vocabulary
    int kmeans_iterations = 10;
    uint64_t seed = 1;

    bool operator==(const ViewBuildParams&) const = default;
};

using features::PartWords;
using features::Words;

struct ViewData {
    ViewBuildParams params;
    std::map<std::string, glm::vec3> common_view;  // by label
    features::Vocabularies vocabularies;           // indexed by index::Term
    std::vector<std::vector<PartWords>> words;     // [model][part]
};

// Whether part `part` of model `model` has its words: always in a database read from a file;
// in one still building (database/build.h's BuildSchedule), only in its finished class groups.
bool has_words(const ViewData& data, size_t model, size_t part);

// Serialised form for the .s2db "views" section; decode throws io::FileError naming `origin`.
std::vector<uint8_t> encode_view_data(const ViewData& data);
ViewData decode_view_data(const std::vector<uint8_t>& bytes, const std::string& origin);

// The parameters alone, every field (the build's resume fingerprint uses them too).
void write_view_params(io::ByteWriter& w, const ViewBuildParams& params);
ViewBuildParams read_view_params(io::ByteReader& r);

// What the drawings of a collection depend on, as one checksum: every drawing parameter, and
// each model's name, part labels and meshes. The build's resume folder and the whole-object
// cache are keyed by it, so any change starts them afresh.
uint64_t drawing_fingerprint(const std::vector<Model>& models, const ViewBuildParams& params);

}  // namespace s2d::database
