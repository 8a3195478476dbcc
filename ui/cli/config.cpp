#include "ui/cli/config.h"

#include "engine/faults/injected_faults.h"

#include <cstdio>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace s2d::cli {

void arm_injected_fault_from_environment() {
    if (const char* fault = std::getenv("S2D_INJECT_FAULT"); fault && *fault) faults::arm_fault(fault);
}

gpu::ContextOptions context_options_from_environment(const std::string& device_flag) {
    gpu::ContextOptions options;
    const char* device = std::getenv("S2D_DEVICE");
    options.device_selector = !device_flag.empty() ? device_flag : (device ? device : "");
    const char* validation = std::getenv("S2D_VALIDATION");
    options.validation = validation && std::string(validation) == "1";
    return options;
}

}  // namespace s2d::cli

namespace s2d::cli {

void prepare_output_dir(const std::filesystem::path& dir) {
    std::error_code ec;
    std::filesystem::create_directories(dir, ec);
    if (ec) throw std::runtime_error(dir.string() + ": cannot create output folder (" + ec.message() + ")");
    std::filesystem::path probe = dir / ".s2d-write-test";
    if (FILE* f = std::fopen(probe.string().c_str(), "wb")) {
        std::fclose(f);
        std::filesystem::remove(probe, ec);
    } else {
        throw std::runtime_error(dir.string() + ": output folder is not writable");
    }
}

std::filesystem::path cache_directory() {
    if (const char* xdg = std::getenv("XDG_CACHE_HOME"); xdg && *xdg) return std::filesystem::path(xdg) / "s2d";
    if (const char* home = std::getenv("HOME"); home && *home) return std::filesystem::path(home) / ".cache" / "s2d";
    return std::filesystem::temp_directory_path() / "s2d-cache";
}

std::filesystem::path whole_object_cache_directory() { return cache_directory() / "whole-object"; }

}  // namespace s2d::cli
