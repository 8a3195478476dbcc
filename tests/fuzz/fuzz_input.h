#pragma once
// What every fuzz target shares. s2d's readers take paths (they read through io::read_file,
// whose limits are part of what is tested), so each input is written to a file first, in a
// folder of this process's own under /dev/shm (memory, not disk), named with the extension
// the reader dispatches on.
//
// The outcome each target accepts: the reader returns, or it throws an exception derived from
// std::exception whose message names the file (the project's rule for bad input). Anything
// else (a crash, a sanitizer report, a leak, an exception of another kind or one that does
// not say which file) aborts the run, and libFuzzer keeps the input that did it.
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <string_view>
#include <vector>

namespace s2d::fuzz {

// Writes the input to this process's scratch folder as "input" + extension (".off", ".json").
std::filesystem::path write_input(const uint8_t* data, size_t size, const std::string& extension);
// The scratch folder itself, for inputs made of several files.
const std::filesystem::path& scratch_folder();

// Inputs made of several files (a mesh and its labels, a database's sections) hold them one
// after another, separated by kPartSeparator; the seeds do, and the dictionaries name it.
inline constexpr std::string_view kPartSeparator = "\n--8<--\n";
std::vector<std::string> split_parts(const uint8_t* data, size_t size);

// Runs `read`; aborts unless it returns or throws a std::exception naming `file`.
void expect_read_or_refusal(const std::filesystem::path& file, const std::function<void()>& read);

}  // namespace s2d::fuzz
