#pragma once
// A vocabulary on its own, as a small binary file (.s2dv):
//   "S2DV" | u32 format version | u32 dims | u32 words | words*dims f32 | u64 XXH3 of all before
// little-endian, written atomically. A damaged, truncated or newer file is refused with a
// message saying which.
#include <filesystem>

#include "engine/index/vocabulary.h"

namespace s2d::index {

inline constexpr uint32_t kVocabularyFormatVersion = 1;

void write_vocabulary(const std::filesystem::path& path, const Vocabulary& vocabulary);
Vocabulary read_vocabulary(const std::filesystem::path& path);

}  // namespace s2d::index
