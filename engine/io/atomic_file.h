#pragma once
// Files that are never half-written: the bytes go to a temporary file beside the target,
// are flushed to disk (fsync), and the temporary file is renamed over the target, so a reader
// sees either the old file or the new one, never a mixture, even after a crash or a kill.
#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>

namespace s2d::io {

class FileError : public std::runtime_error {
public:
    using std::runtime_error::runtime_error;
};

void write_file_atomically(const std::filesystem::path& path, std::span<const uint8_t> bytes);
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

// The most bytes s2d reads from one file of text (JSON, strokes, sessions, scripts, label files):
// a larger one is refused before it is read, so hostile input cannot take unbounded memory.
constexpr std::uintmax_t kMostTextBytes = std::uintmax_t(64) << 20;
// And from any file (databases, vocabularies): their sections are checked against their sizes.
constexpr std::uintmax_t kMostFileBytes = std::uintmax_t(16) << 30;

// The whole file; throws FileError naming the path, also when it has more than `most_bytes`.
std::string read_file(const std::filesystem::path& path, std::uintmax_t most_bytes = kMostFileBytes);
// read_file with the text limit.
inline std::string read_text_file(const std::filesystem::path& path) { return read_file(path, kMostTextBytes); }

// 64-bit xxHash of `bytes` (XXH3), the checksum of every s2d file.
uint64_t checksum(std::span<const uint8_t> bytes);

// Whether a wrong checksum refuses a file: always, except in a fuzz target (tests/fuzz), which
// turns it off so that mutated input reaches the decoders behind the checksum instead of stopping
// at it. The switch exists only in fuzzing builds (FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION, the
// convention of libFuzzer and OSS-Fuzz); the test suite runs in the same build and never calls it.
bool checksums_refuse();
#ifdef FUZZING_BUILD_MODE_UNSAFE_FOR_PRODUCTION
void accept_wrong_checksums_for_fuzzing();
#endif

}  // namespace s2d::io
