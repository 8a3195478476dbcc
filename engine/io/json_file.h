#pragma once
// JSON as s2d reads it from outside: parsed with a nesting limit, so a file nested deeper than
// any s2d file ever is (kMostJsonDepth) is refused while it is parsed, before the recursive
// copies, comparisons and destructors of nlohmann::json could overflow the stack on it.
#include <filesystem>
#include <string_view>

#include <nlohmann/json.hpp>

namespace s2d::io {

constexpr int kMostJsonDepth = 64;

// Throws FileError "<origin>: not valid JSON (...)" or "<origin>: nested more than 64 deep".
nlohmann::json parse_json(std::string_view text, const std::string& origin);

// A JSON file read whole (at most kMostTextBytes); throws io::FileError naming the file when it
// cannot be read or parsed (with nlohmann's description of where).
nlohmann::json read_json_file(const std::filesystem::path& path);

}  // namespace s2d::io
