#pragma once
// The kinds of source folder s2d builds from, one entry each in a table: how a folder of the
// kind is recognised, how its models are listed (in the source's own order, before any is
// imported, so imports run in parallel and shards can take their share), how one model is
// imported, and which label mapping the kind reads by default. database/sources runs them.
#include <filesystem>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "database/import_labeled_off.h"
#include "database/sources.h"

namespace s2d::database {

// One model to import: a file (or PartNet shape folder) and what it needs.
struct ModelJob {
    std::filesystem::path file;
    std::filesystem::path labels;             // the labels file, for the kinds that keep them apart
    std::optional<ObjectClass> object_class;  // known before import (a glTF file may name its own)
    std::string key;                          // its line in the source's listing, and its model key
};

struct FolderSourceKind {
    SourceKind kind;
    const char* name;
    // The source's units when request.path is a folder of this kind; nothing when it is not.
    // Throws when it is, but something asked for is not there.
    std::optional<DetectedSource> (*detect)(const SourceRequest& request);
    // Every model the source holds, in its order, at most request.limit per unit or class;
    // what is skipped goes to report's warnings.
    std::vector<ModelJob> (*list)(const SourceRequest& request, const DetectedSource& source, ImportReport* report);
    Model (*import)(const ModelJob& job, const SourceRequest& request, const DetectedSource& source,
                    const ImportOptions& options, ImportReport* report);
    // The label mapping for the kind, with request.mapping (a file) on top or instead.
    LabelMapping (*mapping)(const SourceRequest& request);
};

// In the order folders are recognised: PartNet before the OBJ folders (its shapes keep their
// meshes in objs/*.obj), COSEG before them too (a COSEG folder may hold OBJ files beside).
std::span<const FolderSourceKind> folder_source_kinds();
const FolderSourceKind& folder_source_kind(SourceKind kind);

}  // namespace s2d::database
