#include "engine/io/section_file.h"

#include <algorithm>
#include <cstring>
#include <memory>

#include <zstd.h>

#include "engine/io/byte_stream.h"

namespace s2d::io {

namespace {

// One compression and one decompression context per thread, kept from section to section.
// A fresh context allocates and clears its tables and stream buffers (a few hundred KB, past
// the size the instrumented allocator maps afresh), which measured as most of the time in
// writing and reading a small file; a kept one keeps the buffers of the largest section it handled.
ZSTD_CCtx* compression_context() {
    thread_local const std::unique_ptr<ZSTD_CCtx, size_t (*)(ZSTD_CCtx*)> context(ZSTD_createCCtx(), ZSTD_freeCCtx);
    return context.get();
}

ZSTD_DCtx* decompression_context() {
    thread_local const std::unique_ptr<ZSTD_DCtx, size_t (*)(ZSTD_DCtx*)> context(ZSTD_createDCtx(), ZSTD_freeDCtx);
    return context.get();
}

}  // namespace

const std::vector<uint8_t>& SectionFile::get(const std::string& name) const {
    auto it = sections_.find(name);
    if (it == sections_.end())
        throw FileError((origin_.empty() ? std::string("database") : origin_) + ": has no section '" + name + "'");
    return it->second;
}

void SectionFile::write(const std::filesystem::path& path, const char magic[4], uint32_t version) const {
    std::vector<std::vector<uint8_t>> stored;
    for (const auto& [name, raw] : sections_) {
        std::vector<uint8_t> out(ZSTD_compressBound(raw.size()));
        ZSTD_CCtx* context = compression_context();
        if (context == nullptr) throw FileError(path.string() + ": no memory to compress section " + name);
        size_t n = ZSTD_compressCCtx(context, out.data(), out.size(), raw.data(), raw.size(), 3);
        if (ZSTD_isError(n))
            throw FileError(path.string() + ": compressing section " + name + " failed: " + ZSTD_getErrorName(n));
        out.resize(n);
        stored.push_back(std::move(out));
    }
    // The header's size does not depend on the offsets, so lay it out once to learn it.
    auto header = [&](uint64_t base) {
        ByteWriter w;
        w.bytes().insert(w.bytes().end(), magic, magic + 4);
        w.u32(version);
        w.u32(uint32_t(sections_.size()));
        uint64_t offset = base;
        size_t i = 0;
        for (const auto& [name, raw] : sections_) {
            w.string(name);
            w.u64(offset);
            w.u64(stored[i].size());
            w.u64(raw.size());
            w.u64(checksum(stored[i]));
            offset += stored[i].size();
            ++i;
        }
        w.u64(checksum(w.bytes()));
        return w.bytes();
    };
    std::vector<uint8_t> bytes = header(0);
    bytes = header(bytes.size());
    for (const auto& s : stored) bytes.insert(bytes.end(), s.begin(), s.end());
    write_file_atomically(path, bytes);
}

namespace {

// Decompresses a section, growing the buffer with what actually comes out (doubling, from 1
// MiB), so a header or a frame that claims gigabytes it does not hold costs no more memory
// than the data there; more or less data than `claimed` is an error.
std::vector<uint8_t> inflate(std::span<const uint8_t> stored, uint64_t claimed, const std::string& what) {
    ZSTD_DCtx* context = decompression_context();
    if (context == nullptr) throw FileError(what + ": no memory to decompress it");
    // A section that failed part-way leaves the context mid-frame; every section starts afresh.
    ZSTD_DCtx_reset(context, ZSTD_reset_session_only);
    std::vector<uint8_t> out;
    ZSTD_inBuffer in{stored.data(), stored.size(), 0};
    size_t produced = 0;
    for (;;) {
        if (produced == out.size()) {
            // One byte past the claim, so a section holding more than it claims is caught.
            const uint64_t next =
                std::min<uint64_t>(claimed + 1, std::max<uint64_t>(2 * out.size(), uint64_t(1) << 20));
            if (next <= out.size())
                throw FileError(what + ": holds more than the " + std::to_string(claimed) + " bytes it claims");
            out.resize(size_t(next));
        }
        ZSTD_outBuffer o{out.data(), out.size(), produced};
        const size_t left = ZSTD_decompressStream(context, &o, &in);
        if (ZSTD_isError(left)) throw FileError(what + " does not decompress (" + ZSTD_getErrorName(left) + ")");
        produced = o.pos;
        if (produced > claimed)
            throw FileError(what + ": holds more than the " + std::to_string(claimed) + " bytes it claims");
        if (left == 0) break;  // the frame is complete
        if (in.pos == in.size && o.pos < o.size)
            throw FileError(what + " is cut short (it claims " + std::to_string(claimed) + " bytes)");
    }
    if (produced != claimed)
        throw FileError(what + " claims " + std::to_string(claimed) + " bytes but holds " + std::to_string(produced));
    out.resize(produced);
    return out;
}

}  // namespace

SectionFile SectionFile::read(const std::filesystem::path& path, const char magic[4], uint32_t newest_version,
                              uint32_t* version_out) {
    const std::string name = path.string();
    std::string data = read_file(path);
    std::span<const uint8_t> bytes(reinterpret_cast<const uint8_t*>(data.data()), data.size());
    if (bytes.size() < 12 || std::memcmp(bytes.data(), magic, 4) != 0)
        throw FileError(name + ": not an s2d " + std::string(magic, 4) + " file");
    ByteReader r(bytes.subspan(4), name + " header");
    uint32_t version = r.u32("format version");
    if (version > newest_version)
        throw FileError(name + ": format version " + std::to_string(version) + " is newer than this s2d reads (" +
                        std::to_string(newest_version) + "); update s2d or rebuild the database");
    if (version_out) *version_out = version;
    uint32_t count = r.u32("section count");
    struct Entry {
        std::string name;
        uint64_t offset, stored, raw, sum;
    };
    std::vector<Entry> entries;
    for (uint32_t i = 0; i < count; ++i) {
        Entry e;
        e.name = r.string("section name");
        e.offset = r.u64("section offset");
        e.stored = r.u64("section size");
        e.raw = r.u64("section raw size");
        e.sum = r.u64("section checksum");
        entries.push_back(std::move(e));
    }
    size_t header_end = 4 + r.position();
    uint64_t header_sum = r.u64("header checksum");
    if (checksums_refuse() && checksum(bytes.subspan(0, header_end)) != header_sum)
        throw FileError(name + ": header checksum mismatch, the file is damaged");
    SectionFile file;
    file.origin_ = name;
    for (const Entry& e : entries) {
        if (e.offset > bytes.size() || e.stored > bytes.size() - e.offset)
            throw FileError(name + ": truncated: section " + e.name + " needs bytes up to " +
                            std::to_string(e.offset + e.stored) + ", the file has " + std::to_string(bytes.size()));
        std::span<const uint8_t> stored = bytes.subspan(size_t(e.offset), size_t(e.stored));
        if (checksums_refuse() && checksum(stored) != e.sum)
            throw FileError(name + ": section " + e.name + " is damaged (checksum mismatch)");
        std::vector<uint8_t> raw = inflate(stored, e.raw, name + ": section " + e.name);
        file.sections_[e.name] = std::move(raw);
    }
    return file;
}

}  // namespace s2d::io
