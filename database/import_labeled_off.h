#pragma once
// Importers of labelled single meshes: the Labeled PSB's OFF + "<id>_labels.txt" (pairs of
// lines: a label name, then the 1-based indices of its faces) and COSEG's OFF + ".seg" (one
// integer label per face, with a label-name map). Parts are cut out along label boundaries,
// orientation is normalised from where the labelled parts sit, and the model is analysed
// (database/part_cutting.h).
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "database/label_mapping.h"
#include "engine/database/model.h"
#include "database/orientation.h"
#include "database/part_cutting.h"

namespace s2d::database {

struct ImportOptions {
    LabelMapping mapping = labeled_psb_mapping();
    OrientationOverrides overrides;  // by model key, e.g. "Table/145"
    AnalysisParams analysis;
};

struct ImportReport {
    std::vector<std::string> warnings;
    // Parts left out because no label maps them (PartNet), by path: in how many models.
    std::map<std::string, size_t> left_out;
};

// Per-face source labels from a Labeled PSB labels file; throws naming the file and line for
// faces that do not exist (a labels file for another mesh), faces labelled twice, or faces
// left without a label.
std::vector<std::string> read_psb_labels(const std::filesystem::path& path, size_t face_count);

// Per-face source labels from a COSEG .seg file: `names` for its integer labels, or, when
// `names` is empty, the number itself (a label mapping then says what "1", "2", ... are).
std::vector<std::string> read_coseg_labels(const std::filesystem::path& path, size_t face_count,
                                           const std::map<int, std::string>& names);

// One labelled mesh as a model; `key` names it for overrides and in the model name.
Model import_labeled_mesh(const std::filesystem::path& mesh_path, const std::vector<std::string>& source_labels,
                          ObjectClass c, const std::string& key, const ImportOptions& options,
                          ImportReport* report = nullptr);
// The same for a mesh already read (or put together from several files); `source` names it in
// messages and in the model's record.
Model import_labeled_mesh(geometry::Mesh mesh, const std::vector<std::string>& source_labels, ObjectClass c,
                          const std::string& key, const std::string& source, const ImportOptions& options,
                          ImportReport* report = nullptr);

}  // namespace s2d::database
