#pragma once
// Importer of PartNet shapes (Mo et al., CVPR 2019), the data_v0 layout: one folder per shape
// holding meta.json (model_cat: "Chair", "Table", "Lamp", "Vase", ...), result.json (the part
// hierarchy: nodes with name, text, id, children, and objs on the leaves) and objs/NAME.obj (every
// part's mesh, all in one frame, each triangle written twice, once per winding).
//
// Labels: PartNet's hierarchy is deeper and finer than s2d's labels (a chair back is a surface,
// a frame, bars and a connector). Walking from the root down, a part takes the label of the first
// node whose path ("chair/chair_back") or name ("chair_back") the mapping knows; so the level is
// chosen where the names appear, whatever is-a levels ("table/regular_table") lie above it.
// A subtree no entry reaches is reported by its path and left out of the model, never silently.
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "database/import_labeled_off.h"
#include "database/label_mapping.h"
#include "engine/database/model.h"

namespace s2d::database {

// Whether `dir` is one PartNet shape folder (it holds result.json and meta.json).
bool is_partnet_shape(const std::filesystem::path& dir);

// s2d's class for a PartNet category (model_cat), or nullopt for one s2d has no labels for.
std::optional<ObjectClass> partnet_class(const std::string& model_cat);

// The default mapping from PartNet's part names to s2d's labels for Chair, Table, Lamp and Vase.
LabelMapping partnet_mapping();
// The default with a user's mapping file on top: its entries add names or replace defaults.
LabelMapping partnet_mapping_with(const LabelMapping& user);

struct PartNetMeta {
    std::string category;  // meta.json's model_cat
    std::string anno_id;   // meta.json's anno_id (the folder's name when absent)
};
// meta.json alone (a collection's shapes are sorted by category before any is imported).
PartNetMeta read_partnet_meta(const std::filesystem::path& dir);

struct PartNetShape {
    std::filesystem::path dir;
    PartNetMeta meta;
    struct Node {
        std::string name;
        std::vector<std::string> objs;  // mesh base names in objs/
        std::vector<Node> children;
    };
    Node root;
};

// Reads meta.json and result.json; throws naming the file and what is wrong (a missing key, a
// value of the wrong type, an obj name that leaves objs/).
PartNetShape read_partnet_shape(const std::filesystem::path& dir);

struct PartNetLabelling {
    std::vector<std::pair<std::string, std::string>> objs;  // (obj name, s2d label), in tree order
    std::vector<std::string> unmapped;                      // paths of the subtrees no entry reaches
};

// Labels every obj of the shape; throws naming result.json when an obj is listed twice.
PartNetLabelling label_partnet_parts(const PartNetShape& shape, ObjectClass c, const LabelMapping& mapping);

// The shape as a model: its labelled objs read, made one-sided (geometry/one_sided.h) and cut
// into parts. Unmapped subtrees become warnings in `report` ("...: left out chair/footrest (3
// objs): no label maps it; add it to the label mapping file"). Throws when nothing maps.
Model import_partnet_shape(const PartNetShape& shape, ObjectClass c, const ImportOptions& options,
                           ImportReport* report = nullptr);

}  // namespace s2d::database
