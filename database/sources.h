#pragma once
// The collections a user has, as the build reads them: each source is a folder whose layout
// says what it is (or the generator), imported through the matching importer with its own
// label mapping. Kinds recognised, in the order they are tried:
//   Labeled PSB  <Category>/<id>.off with <id>_labels.txt, any subset of its category folders
//   COSEG        shapes/*.off with gt/*.seg (the COSEG download), or *.off beside *.seg; one
//                class per folder, named by the folder (Large-Chairs, vases, ...) or --class
//   OBJ folder   *.obj whose groups or objects name the parts, in the folder or in class-named
//                subfolders (chair/, tables/, ...)
//   PartNet      data_v0 shape folders (meta.json, result.json, objs/), or one such folder;
//                each shape's class from its model_cat (database/import_partnet.h)
//   glTF folder  *.glb / *.gltf whose nodes name the parts (s2d generate writes these)
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "database/generator.h"
#include "database/import_labeled_off.h"
#include "engine/database/meta.h"
#include "engine/database/model.h"

namespace s2d::database {

enum class SourceKind { LabeledPsb, Coseg, PartNet, ObjFolder, GltfFolder, Generator };
const char* source_kind_name(SourceKind kind);  // "labeled-psb", "coseg", "partnet", "obj-folder", ...

struct SourceRequest {
    std::filesystem::path path;                // the folder (unused for the generator)
    std::optional<GeneratorParams> generator;  // set: the procedural collection instead of a folder
    std::optional<ObjectClass> object_class;   // for folders that do not say which class they hold
    std::filesystem::path mapping;             // label-mapping file for this source (empty: the format's own;
                                               // PartNet: entries on top of its default)
    std::vector<std::string> categories;       // Labeled PSB: these category folders; PartNet: these model_cat
                                               // values, any case (empty: every one present)
    size_t limit = 0;                          // at most this many models per category or class (0: all)
};

// Which of a source's models an import takes, by their place in the source's own order (the
// order of a whole import: file order within each unit, the generator's index order). A sharded
// build (database/shards.h) takes every N-th model of every source, starting at the K-th, so
// the shards together are the whole collection and each model is in one shard; the vocabulary
// stage takes a seeded sample.
struct ModelSelection {
    uint32_t shard = 0, shards = 1;  // models whose place % shards == shard
    size_t sample = 0;               // then, at most this many of those, picked with `seed` (0: all)
    uint64_t seed = 1;
    bool whole() const { return shards == 1 && sample == 0; }
};

// One unit of a source: a folder of one class's files, or a PSB category.
struct SourceUnit {
    std::filesystem::path dir;
    std::optional<ObjectClass> object_class;
    std::string category;  // Labeled PSB: the category folder's name
};

struct DetectedSource {
    SourceKind kind = SourceKind::GltfFolder;
    std::vector<SourceUnit> units;
    std::vector<std::string> notes;  // what was skipped, and why
};

// What kind of source `request.path` is and which folders of it hold models. Throws naming the
// folder, what was looked for and what was found there when it is none of the kinds above, or
// when a class cannot be told.
DetectedSource detect_source(const SourceRequest& request);

// The COSEG Large-Chairs label ids (1 back, 2 seat, 3 legs, as the sample's geometry shows);
// other COSEG sets need a mapping file.
LabelMapping coseg_mapping();

struct ImportedSource {
    SourceRecord record;
    std::vector<Model> models;
    std::vector<size_t> places;  // each model's place in the source's order (ModelSelection)
    size_t listed = 0;           // the models the whole source has
    uint64_t listing = 0;        // XXH3 of the source's kind and every model's file (or index), in order
    std::map<std::string, nlohmann::json> styles;  // the generator's styles, by model name, where known
};

// The places `selection` takes among `listed` models, in order.
std::vector<size_t> selected_places(const ModelSelection& selection, size_t listed);

// Detects and imports one source, the models `selection` takes; models are analysed in parallel.
ImportedSource import_source(const SourceRequest& request, const OrientationOverrides& overrides,
                             const AnalysisParams& analysis, ImportReport* report = nullptr,
                             const std::function<void(size_t, size_t)>& progress = {},
                             const ModelSelection& selection = {});

}  // namespace s2d::database
