#include "engine/io/json_file.h"

#include "engine/io/atomic_file.h"

namespace s2d::io {

nlohmann::json read_json_file(const std::filesystem::path& path) {
    std::string text = read_file(path);
    try {
        return nlohmann::json::parse(text);
    } catch (const nlohmann::json::parse_error& e) {
        throw FileError(path.string() + ": not valid JSON (" + e.what() + ")");
    }
}

}  // namespace s2d::io
