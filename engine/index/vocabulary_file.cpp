#include "engine/index/vocabulary_file.h"

#include <cstring>
#include <vector>

#include "engine/io/atomic_file.h"

namespace s2d::index {
namespace {
constexpr char kMagic[4] = {'S', '2', 'D', 'V'};

template <typename T>
void put(std::vector<uint8_t>& out, const T& v) {
    const auto* p = reinterpret_cast<const uint8_t*>(&v);
    out.insert(out.end(), p, p + sizeof(T));
}
}  // namespace

void write_vocabulary(const std::filesystem::path& path, const Vocabulary& v) {
    std::vector<uint8_t> bytes(kMagic, kMagic + 4);
    put(bytes, kVocabularyFormatVersion);
    put(bytes, uint32_t(v.dims));
    put(bytes, uint32_t(v.size()));
    const auto* f = reinterpret_cast<const uint8_t*>(v.centroids.data());
    bytes.insert(bytes.end(), f, f + v.centroids.size() * 4);
    put(bytes, io::checksum(bytes));
    io::write_file_atomically(path, bytes);
}

Vocabulary read_vocabulary(const std::filesystem::path& path) {
    std::string data = io::read_file(path);
    const std::string name = path.string();
    if (data.size() < 24 || std::memcmp(data.data(), kMagic, 4) != 0)
        throw io::FileError(name + ": not an s2d vocabulary file");
    uint32_t version, dims, words;
    std::memcpy(&version, data.data() + 4, 4);
    std::memcpy(&dims, data.data() + 8, 4);
    std::memcpy(&words, data.data() + 12, 4);
    if (version > kVocabularyFormatVersion)
        throw io::FileError(name + ": format version " + std::to_string(version) + " is newer than this s2d reads (" +
                            std::to_string(kVocabularyFormatVersion) + ")");
    size_t expected = 16 + size_t(dims) * words * 4 + 8;
    if (dims == 0 || words == 0 || data.size() != expected)
        throw io::FileError(name + ": truncated or padded (" + std::to_string(data.size()) + " bytes, expected " +
                            std::to_string(expected) + ")");
    uint64_t stored;
    std::memcpy(&stored, data.data() + expected - 8, 8);
    if (io::checksums_refuse() && io::checksum({reinterpret_cast<const uint8_t*>(data.data()), expected - 8}) != stored)
        throw io::FileError(name + ": checksum mismatch, the file is damaged");
    Vocabulary v;
    v.dims = int(dims);
    v.centroids.resize(size_t(dims) * words);
    std::memcpy(v.centroids.data(), data.data() + 16, v.centroids.size() * 4);
    return v;
}

}  // namespace s2d::index
