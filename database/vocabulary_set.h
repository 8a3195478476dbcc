#pragma once
// The vocabulary set of a sharded build (`s2d vocabularies ... --out V.s2dvs`): the drawing
// parameters, every label's common view and the three vocabularies, trained on a seeded sample
// of a collection, and which collection that was. Every shard describes its parts with it, so
// their words are the words one machine would give with the same set.
//
// A sectioned file, `.s2dvs` (engine/io/section_file.h, magic "S2VS", written atomically, a
// checksum per section; a single vocabulary is the other format, `.s2dv`, engine/index/vocabulary_file): "meta" (JSON:
// what made it, the collection's sources, the sample) and "views" (a database's views section without words).
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

#include "engine/database/view_data.h"

namespace s2d::database {

inline constexpr uint32_t kVocabularySetFormatVersion = 1;

struct VocabularySet {
    ViewData trained;                                      // params, common views, vocabularies; no words
    std::string created_by;                                // "s2d 0.1.0"
    nlohmann::json collection = nlohmann::json::object();  // sources (path, kind, listed, listing), sample, seed
};

void write_vocabulary_set(const std::filesystem::path& path, const VocabularySet& set);
// Throws io::FileError naming the file and what is wrong; a single vocabulary (.s2dv of `s2d
// features --vocab`) is told apart and refused as such.
VocabularySet read_vocabulary_set(const std::filesystem::path& path);

// XXH3 of the trained data as stored, in hex: what a shard records to say which set it used.
std::string vocabulary_set_id(const VocabularySet& set);

}  // namespace s2d::database
