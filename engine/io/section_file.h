#pragma once
// A file of named, individually compressed and checksummed sections: the .s2db database store.
//
//   "S2DB" | u32 format version | u32 section count
//   per section: u32 name length, name | u64 offset | u64 stored size | u64 raw size | u64 XXH3 of stored bytes
//   u64 XXH3 of everything above
//   section payloads (zstd, level 3)
//
// Written atomically. Reading checks the magic, then the version (a newer file is refused
// with its version), then the header checksum, then each section's size against the file's
// (truncation) and its checksum (damage) before decompressing it; each failure has its own
// message naming the file and the section.
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "engine/io/atomic_file.h"

namespace s2d::io {

class SectionFile {
public:
    void set(const std::string& name, std::vector<uint8_t> raw) { sections_[name] = std::move(raw); }
    bool has(const std::string& name) const { return sections_.count(name) != 0; }
    // Throws FileError when the section is missing.
    const std::vector<uint8_t>& get(const std::string& name) const;
    const std::map<std::string, std::vector<uint8_t>>& sections() const { return sections_; }

    // `magic`: four characters naming the kind of file.
    void write(const std::filesystem::path& path, const char magic[4], uint32_t version) const;
    static SectionFile read(const std::filesystem::path& path, const char magic[4], uint32_t newest_version,
                            uint32_t* version = nullptr);

private:
    std::string origin_;
    std::map<std::string, std::vector<uint8_t>> sections_;
};

}  // namespace s2d::io
