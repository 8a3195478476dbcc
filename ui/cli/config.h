#pragma once
// The one place that reads the environment. Algorithms never do: they get params structs.
//   S2D_DEVICE      Vulkan device index or name substring (overridden by --device)
//   S2D_VALIDATION  1 to load the Khronos validation layer
//   XDG_CACHE_HOME, HOME  where the default database is cached
#include <filesystem>

#include "engine/gpu/context.h"

namespace s2d::cli {

gpu::ContextOptions context_options_from_environment(const std::string& device_flag);
// Arms the fault S2D_INJECT_FAULT names (engine/faults/injected_faults.h), for the tests.
void arm_injected_fault_from_environment();

// Creates `dir` (and its parents) and checks that files can be written into it; throws
// naming the folder otherwise, before any work is done.
void prepare_output_dir(const std::filesystem::path& dir);

// Where s2d caches what it builds: $XDG_CACHE_HOME/s2d, else $HOME/.cache/s2d.
std::filesystem::path cache_directory();
// Where whole-object drawings are kept between runs (engine/retrieval/whole_object_cache.h).
std::filesystem::path whole_object_cache_directory();

}  // namespace s2d::cli
