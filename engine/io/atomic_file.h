#pragma once
// Files that are never half-written: the bytes go to a temporary file beside the target,
// are flushed to disk (fsync), and the temporary file is renamed over the target, so a reader
// sees either the old file or the new one, never a mixture, even after a crash or a kill.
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

// The whole file; throws FileError naming the path.
std::string read_file(const std::filesystem::path& path);

// 64-bit xxHash of `bytes` (XXH3), the checksum of every s2d file.
uint64_t checksum(std::span<const uint8_t> bytes);

}  // namespace s2d::io
