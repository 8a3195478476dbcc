#pragma once
// The .s2db database file (engine/io/section_file.h): one file, magic "S2DB", a format version,
// zstd-compressed sections with a checksum each, written atomically.
//
// Sections: "meta" (JSON: what built it, from which sources, stage times, representatives,
// styles; engine/database/meta.h), "models" (every model's parts, pieces, OBBs, counterparts,
// contacts and mirror plane), and, once built, "views" (every drawing parameter, common views,
// the three vocabularies, every part's words per drawing; the TF-IDF histograms and inverted
// indexes are rebuilt from these at load time; engine/database/view_data.h).
#include <filesystem>
#include <string>
#include <vector>

#include <optional>

#include "engine/database/meta.h"
#include "engine/database/model.h"
#include "engine/database/view_data.h"

namespace s2d::database {

// Version 3: the views section stores every drawing parameter (contours, normalisation, GALF,
// the drawing rules' version) and the meta section has named fields. Version 2 kept only some
// of them, so its drawings cannot be described again exactly: files of older versions are
// refused with how to rebuild them; files of newer ones too. Version 4 adds the fading of weak
// suggestive contours (ContourParams::sc_fade) to the drawing parameters.
inline constexpr uint32_t kDatabaseFormatVersion = 4;

struct Database {
    std::vector<Model> models;
    BuildMeta meta;
    std::optional<ViewData> views;  // the matching data, once built
    // XXH3 of the matching data as stored (encode_view_data): the same collection and
    // parameters give the same value on every run and machine. Set by read_database from the
    // bytes it read (free); describe() computes it when unset.
    std::optional<uint64_t> views_checksum;
    // In a shard of a sharded build only: each model's Light Field Descriptor, flat
    // (database/light_field), so the merge finds the representatives without drawing every
    // model's silhouettes again. Section "light_fields".
    std::vector<std::vector<float>> light_fields;
};

void write_database(const std::filesystem::path& path, const Database& db);
// Throws io::FileError naming the file and what is wrong (not a database, newer version,
// damaged or truncated section).
Database read_database(const std::filesystem::path& path);

// Bytes of the "models" section (also used by tests to compare contents exactly).
std::vector<uint8_t> encode_models(const std::vector<Model>& models);
std::vector<Model> decode_models(const std::vector<uint8_t>& bytes, const std::string& origin);

// What `s2d info` prints: classes, models, parts per label, build parameters, file size.
std::string describe(const Database& db, const std::filesystem::path& path);

}  // namespace s2d::database
