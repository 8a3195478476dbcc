#include "engine/io/json_file.h"

#include "engine/io/atomic_file.h"

namespace s2d::io {
namespace {

struct TooDeep {};

}  // namespace

nlohmann::json parse_json(std::string_view text, const std::string& origin) {
    // The parser itself is iterative; its callback sees the depth of every value as it opens.
    const nlohmann::json::parser_callback_t limit = [](int depth, nlohmann::json::parse_event_t, nlohmann::json&) {
        if (depth > kMostJsonDepth) throw TooDeep{};
        return true;
    };
    try {
        return nlohmann::json::parse(text, limit);
    } catch (const TooDeep&) {
        throw FileError(origin + ": nested more than " + std::to_string(kMostJsonDepth) +
                        " deep, deeper than any s2d file");
    } catch (const nlohmann::json::parse_error& e) {
        throw FileError(origin + ": not valid JSON (" + e.what() + ")");
    } catch (const nlohmann::json::out_of_range& e) {
        // A number past what a double holds (1e400): JSON allows it, s2d's files never have one.
        throw FileError(origin + ": a number out of range (" + e.what() + ")");
    }
}

nlohmann::json read_json_file(const std::filesystem::path& path) {
    return parse_json(read_text_file(path), path.string());
}

}  // namespace s2d::io
