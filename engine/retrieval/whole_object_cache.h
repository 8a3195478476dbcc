#pragma once
// The words of whole-model drawings, kept on disk between processes (the database stores
// drawings of parts only; drawing every model of a view takes ~10 s on 2 cores, a cached view
// loads in milliseconds). One file per database and view:
//
//   DIR/<identity as 16 hex digits>/view-<v>.s2dw, a SectionFile ("S2DW", version 1) with one
//   section "words": u64 identity | u32 view | u32 model count | per model u32 n, n x u16
//
// The identity covers everything the words depend on (whole_object_identity), so a database
// built again differently never reads another's words. A file that is damaged, truncated, of
// another version or of another identity is refused with the reason, and drawn again.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "engine/features/describe.h"
#include "engine/retrieval/retrieval.h"

namespace s2d::retrieval {

inline constexpr uint32_t kWholeObjectCacheVersion = 1;

// The drawings' fingerprint (models, every drawing parameter) and the sketch vocabulary's.
uint64_t whole_object_identity(const RetrievalIndex& index);

std::filesystem::path whole_object_cache_file(const std::filesystem::path& dir, uint64_t identity, int view);

struct CachedWords {
    std::optional<std::vector<features::Words>> words;  // per model; nullopt when not usable
    std::string problem;                                // why not, when the file exists
};
CachedWords read_whole_object_words(const std::filesystem::path& file, uint64_t identity, int view, size_t models);
// Atomic; throws io::FileError when the folder or file cannot be written.
void write_whole_object_words(const std::filesystem::path& file, uint64_t identity, int view,
                              const std::vector<features::Words>& words);

}  // namespace s2d::retrieval
