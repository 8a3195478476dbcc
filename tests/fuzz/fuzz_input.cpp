#include "tests/fuzz/fuzz_input.h"

#include <unistd.h>

#include <cstdio>
#include <cstdlib>
#include <exception>
#include <fstream>

#include "engine/io/atomic_file.h"

namespace s2d::fuzz {

namespace {
// Every fuzz target takes wrong checksums (io::checksums_refuse), so that mutated input reaches
// the decoders behind them. Set before main: this file is linked into every target.
const bool g_checksums_accepted = (io::accept_wrong_checksums_for_fuzzing(), true);
}  // namespace

const std::filesystem::path& scratch_folder() {
    static const std::filesystem::path folder = [] {
        std::error_code ec;
        std::filesystem::path base =
            std::filesystem::is_directory("/dev/shm", ec) ? "/dev/shm" : std::filesystem::temp_directory_path();
        std::filesystem::path f = base / ("s2d-fuzz-" + std::to_string(::getpid()));
        std::filesystem::create_directories(f);
        // libFuzzer ends the process with exit(), so the folder goes with it.
        std::atexit([] {
            std::error_code e;
            std::filesystem::remove_all(scratch_folder(), e);
        });
        return f;
    }();
    return folder;
}

std::filesystem::path write_input(const uint8_t* data, size_t size, const std::string& extension) {
    std::filesystem::path p = scratch_folder() / ("input" + extension);
    std::ofstream out(p, std::ios::binary | std::ios::trunc);
    out.write(reinterpret_cast<const char*>(data), std::streamsize(size));
    out.close();
    if (!out) {
        std::fprintf(stderr, "fuzz: cannot write %s\n", p.c_str());
        std::abort();
    }
    return p;
}

std::vector<std::string> split_parts(const uint8_t* data, size_t size) {
    const std::string_view all(reinterpret_cast<const char*>(data), size);
    std::vector<std::string> parts;
    size_t start = 0;
    for (;;) {
        const size_t at = all.find(kPartSeparator, start);
        parts.emplace_back(all.substr(start, at == std::string_view::npos ? std::string_view::npos : at - start));
        if (at == std::string_view::npos) return parts;
        start = at + kPartSeparator.size();
    }
}

void expect_read_or_refusal(const std::filesystem::path& file, const std::function<void()>& read) {
    try {
        read();
    } catch (const std::exception& e) {
        const std::string message = e.what();
        if (message.find(file.filename().string()) == std::string::npos) {
            std::fprintf(stderr, "fuzz: a refusal that does not name the file %s: %s\n", file.c_str(), message.c_str());
            std::abort();
        }
    } catch (...) {
        std::fprintf(stderr, "fuzz: %s: an exception not derived from std::exception\n", file.c_str());
        std::abort();
    }
}

}  // namespace s2d::fuzz
