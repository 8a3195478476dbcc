#pragma once
// Where a stage runs: the one choice every command and library stage takes (--backend
// auto|vulkan|cpu, and the shaded pictures' --renderer).
//
// The rule for "auto": where a stage can be timed on the spot (the feature stages, which run
// many times over a build), both paths are measured on the work's own input and the faster kept
// (features/feature_backend.h). Where it cannot (a contour drawing or a picture is made once),
// the device type decides: a discrete or integrated GPU takes the work, a CPU Vulkan device
// such as lavapipe leaves it to the CPU paths, which are the faster there (docs/performance.md
// has the measurements). Without a usable device, "auto" runs on the CPU and says so; "vulkan"
// fails with the device's error. Each command prints what it chose.
#include <memory>
#include <string>

#include "engine/gpu/context.h"

namespace s2d::gpu {

enum class Backend { Automatic, Vulkan, Cpu };

// "auto", "vulkan", "cpu"; throws std::invalid_argument naming `option` for anything else.
Backend parse_backend(const std::string& name, const std::string& option = "--backend");
const char* backend_name(Backend backend);

// The device `requested` needs: none for Cpu; the device, or the error, for Vulkan; for
// Automatic the device, or none when no usable one opens (a note on stderr says why, naming
// `what` runs on the CPU instead).
std::unique_ptr<Context> open_device_for(Backend requested, const ContextOptions& options, const std::string& what);

// Automatic resolved without a measurement, by the device type (Vulkan on a GPU, Cpu on a CPU
// device or without one); Vulkan and Cpu stay as they are.
Backend resolve_unmeasured(Backend requested, const Context* context);

}  // namespace s2d::gpu
