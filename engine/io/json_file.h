#pragma once
// A JSON file read whole; throws io::FileError naming the file when it cannot be read or
// parsed (with nlohmann's description of where).
#include <filesystem>

#include <nlohmann/json.hpp>

namespace s2d::io {

nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace s2d::io
