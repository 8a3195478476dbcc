#pragma once
// What `s2d build` and `s2d vocabularies` share: the sources and how each is read, the drawing
// and vocabulary parameters, and the device the feature stages may use.
#include <memory>
#include <string>
#include <vector>

#include <CLI/CLI.hpp>

#include "database/build.h"
#include "engine/gpu/context.h"
#include "ui/cli/commands.h"

namespace s2d::cli {

struct SourceOptions {
    std::vector<std::string> sources;
    std::vector<std::string> categories;
    std::vector<std::string> classes;
    std::vector<std::string> mappings;
    size_t limit = 0;
    std::string overrides;
};

struct ViewOptions {
    database::ViewBuildParams views;
    std::string backend = "auto";
};

void add_source_options(CLI::App* command, SourceOptions& o);
void add_view_options(CLI::App* command, ViewOptions& o);

// The request both commands start from: every source with its options, the overrides, the
// drawing parameters and who builds it.
database::BuildRequest build_request(const SourceOptions& sources, const ViewOptions& views);

// The device the feature stages may use: none for --backend cpu; with auto, a machine without
// a usable Vulkan device builds on the CPU (said so); with vulkan, it is an error.
std::unique_ptr<gpu::Context> build_device(gpu::Backend backend, const GlobalOptions& global);

// "K/N" (0 <= K < N) as a selection of every N-th model from the K-th; throws naming the text.
database::ModelSelection parse_shard(const std::string& text);

}  // namespace s2d::cli
