#include "database/vocabulary_set.h"

#include <cstdio>
#include <fstream>
#include <string_view>

#include "engine/io/json_file.h"
#include "engine/io/section_file.h"

namespace s2d::database {
namespace {

constexpr char kMagic[4] = {'S', '2', 'V', 'S'};

std::string hex64(uint64_t v) {
    char text[17];
    std::snprintf(text, sizeof text, "%016llx", static_cast<unsigned long long>(v));
    return text;
}

}  // namespace

void write_vocabulary_set(const std::filesystem::path& path, const VocabularySet& set) {
    if (!set.trained.words.empty()) throw std::invalid_argument(path.string() + ": a vocabulary set holds no words");
    io::SectionFile file;
    const std::string meta =
        nlohmann::json{{"format", "s2d-vocabulary-set"}, {"created_by", set.created_by}, {"collection", set.collection}}
            .dump(2);
    file.set("meta", std::vector<uint8_t>(meta.begin(), meta.end()));
    file.set("views", encode_view_data(set.trained));
    file.write(path, kMagic, kVocabularySetFormatVersion);
}

VocabularySet read_vocabulary_set(const std::filesystem::path& path) {
    const std::string name = path.string();
    {
        // A single vocabulary shares the extension; say what it is rather than "not S2VS".
        char head[4] = {};
        std::ifstream in(path, std::ios::binary);
        if (in.read(head, 4) && std::string_view(head, 4) == "S2DV")
            throw io::FileError(name +
                                ": a single vocabulary (as `s2d features --vocab` takes), not a vocabulary set; "
                                "`s2d vocabularies SOURCES --out " +
                                name + "` makes the set a sharded build needs");
    }
    io::SectionFile file = io::SectionFile::read(path, kMagic, kVocabularySetFormatVersion);
    const std::vector<uint8_t>& meta_bytes = file.get("meta");
    const nlohmann::json meta = io::parse_json(
        std::string_view(reinterpret_cast<const char*>(meta_bytes.data()), meta_bytes.size()), name + ": section meta");
    // Looked at key by key: nlohmann's value() would throw its own error, without the file's
    // name, for a "format" that is not a string.
    auto format = meta.is_object() ? meta.find("format") : meta.end();
    if (!meta.is_object() || format == meta.end() || !format->is_string() || *format != "s2d-vocabulary-set")
        throw io::FileError(name + ": section meta is not a vocabulary set's");
    VocabularySet set;
    set.created_by =
        meta.contains("created_by") && meta["created_by"].is_string() ? meta["created_by"].get<std::string>() : "";
    if (meta.contains("collection")) set.collection = meta["collection"];
    set.trained = decode_view_data(file.get("views"), name);
    if (!set.trained.words.empty())
        throw io::FileError(name + ": section views holds words; a vocabulary set has none");
    return set;
}

std::string vocabulary_set_id(const VocabularySet& set) { return hex64(io::checksum(encode_view_data(set.trained))); }

}  // namespace s2d::database
