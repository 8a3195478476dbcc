#include "engine/retrieval/whole_object_cache.h"

#include <cstdio>

#include "engine/database/view_data.h"
#include "engine/io/byte_stream.h"
#include "engine/io/section_file.h"

namespace s2d::retrieval {
namespace {
constexpr char kMagic[4] = {'S', '2', 'D', 'W'};
}

uint64_t whole_object_identity(const RetrievalIndex& index) {
    const database::Database& db = index.db();
    const index::Vocabulary& vocabulary = db.views->vocabularies[size_t(index::Term::Sketch)];
    io::ByteWriter w;
    w.u64(database::drawing_fingerprint(db.models, db.views->params));
    w.u64(io::checksum(
        {reinterpret_cast<const uint8_t*>(vocabulary.centroids.data()), vocabulary.centroids.size() * sizeof(float)}));
    return io::checksum(w.bytes());
}

std::filesystem::path whole_object_cache_file(const std::filesystem::path& dir, uint64_t identity, int view) {
    char name[32];
    std::snprintf(name, sizeof name, "%016llx", static_cast<unsigned long long>(identity));
    return dir / name / ("view-" + std::to_string(view) + ".s2dw");
}

CachedWords read_whole_object_words(const std::filesystem::path& file, uint64_t identity, int view, size_t models) {
    CachedWords out;
    std::error_code ec;
    if (!std::filesystem::exists(file, ec)) return out;
    try {
        io::SectionFile f = io::SectionFile::read(file, kMagic, kWholeObjectCacheVersion);
        const std::vector<uint8_t>& bytes = f.get("words");
        io::ByteReader r(bytes, file.string() + ", section words");
        if (r.u64("identity") != identity) r.fail("identity", "made for another database");
        if (r.u32("view") != uint32_t(view)) r.fail("view", "made for another view");
        if (r.u32("model count") != models) r.fail("model count", "made for another number of models");
        std::vector<features::Words> words(models);
        for (features::Words& w : words) w = r.array<uint16_t>("words");
        if (!r.at_end()) r.fail("end", "unexpected bytes after the last model");
        out.words = std::move(words);
    } catch (const std::exception& e) {
        out.problem = e.what();
    }
    return out;
}

void write_whole_object_words(const std::filesystem::path& file, uint64_t identity, int view,
                              const std::vector<features::Words>& words) {
    io::ByteWriter w;
    w.u64(identity);
    w.u32(uint32_t(view));
    w.u32(uint32_t(words.size()));
    for (const features::Words& m : words) w.array(m);
    std::error_code ec;
    std::filesystem::create_directories(file.parent_path(), ec);
    if (ec)
        throw io::FileError(file.parent_path().string() + ": cannot create the cache folder (" + ec.message() + ")");
    io::SectionFile f;
    f.set("words", w.bytes());
    f.write(file, kMagic, kWholeObjectCacheVersion);
}

}  // namespace s2d::retrieval
