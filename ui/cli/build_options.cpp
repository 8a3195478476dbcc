#include "ui/cli/build_options.h"

#include <charconv>
#include <cstdio>
#include <stdexcept>

#include "ui/cli/config.h"

namespace s2d::cli {
namespace {

// An option given once applies to every source; given once per source, to each in order.
std::string per_source(const std::vector<std::string>& values, size_t i, size_t sources, const char* option) {
    if (values.empty()) return "";
    if (values.size() == 1) return values[0];
    if (values.size() != sources)
        throw std::invalid_argument(std::string(option) + " is given " + std::to_string(values.size()) + " times for " +
                                    std::to_string(sources) + " sources: give it once for all, or once per source");
    return values[i];
}

}  // namespace

void add_source_options(CLI::App* cmd, SourceOptions& o) {
    cmd->add_option("sources", o.sources,
                    "folders: Labeled PSB, COSEG (shapes/ + gt/), PartNet (data_v0), OBJ files with groups, glTF files "
                    "with named nodes; mixable")
        ->required();
    cmd->add_option("--categories", o.categories,
                    "Labeled PSB category folders, or PartNet categories, to import (default: every one present)")
        ->delimiter(',');
    cmd->add_option("--class", o.classes,
                    "class of a source whose folder name does not say it (once, or once per source)");
    cmd->add_option("--limit", o.limit, "at most this many models per category or class (0: all)");
    cmd->add_option("--mapping", o.mappings,
                    "label mapping file (JSON), instead of the format's own (once, or once per source)");
    cmd->add_option("--overrides", o.overrides, "orientation overrides (JSON)");
}

void add_view_options(CLI::App* cmd, ViewOptions& o) {
    database::ViewBuildParams& v = o.views;
    cmd->add_option("--views", v.views, "view-sphere directions per part (0: models only)")->capture_default_str();
    cmd->add_option("--size", v.describe.normalize.size, "matching size of the drawings in pixels")
        ->capture_default_str();
    cmd->add_option("--line-width", v.describe.contours.line_width_px, "contour line width in pixels")
        ->capture_default_str();
    cmd->add_option("--sc-threshold", v.describe.contours.sc_threshold,
                    "suggestive-contour threshold (x rtsc feature size^-2)")
        ->capture_default_str();
    cmd->add_option("--sc-fade", v.describe.contours.sc_fade,
                    "drop weak suggestive contours as rtsc's fading does (rtsc: 0.03)")
        ->capture_default_str();
    cmd->add_option("--vocab", v.vocabulary_words, "words per vocabulary")->capture_default_str();
    cmd->add_option("--vocab-samples", v.vocabulary_samples, "features sampled to train a vocabulary")
        ->capture_default_str();
    cmd->add_option("--kmeans-iterations", v.kmeans_iterations, "Lloyd iterations")->capture_default_str();
    cmd->add_option("--backend", o.backend,
                    "where the feature stages run: auto (measure each stage both ways on the build's drawings, keep "
                    "the faster), vulkan, cpu")
        ->capture_default_str();
}

database::BuildRequest build_request(const SourceOptions& o, const ViewOptions& v) {
    database::BuildRequest request;
    for (size_t i = 0; i < o.sources.size(); ++i) {
        database::SourceRequest source;
        source.path = o.sources[i];
        source.categories = o.categories;
        source.limit = o.limit;
        source.mapping = per_source(o.mappings, i, o.sources.size(), "--mapping");
        if (std::string c = per_source(o.classes, i, o.sources.size(), "--class"); !c.empty()) {
            source.object_class = database::parse_class(c);
            if (!source.object_class)
                throw std::invalid_argument("--class '" + c +
                                            "': no such class (chair, table, airplane, bird, vase, lamp)");
        }
        request.sources.push_back(source);
    }
    request.overrides = o.overrides;
    request.views = v.views;
    request.created_by = std::string("s2d ") + S2D_VERSION;
    return request;
}

std::unique_ptr<gpu::Context> build_device(gpu::Backend backend, const GlobalOptions& global) {
    return gpu::open_device_for(backend, context_options_from_environment(global.device), "the feature stages");
}

database::ModelSelection parse_shard(const std::string& text) {
    const size_t slash = text.find('/');
    uint32_t k = 0, n = 0;
    auto number = [](std::string_view s, uint32_t& v) {
        auto [end, ec] = std::from_chars(s.data(), s.data() + s.size(), v);
        return ec == std::errc() && end == s.data() + s.size() && !s.empty();
    };
    if (slash == std::string::npos || !number(std::string_view(text).substr(0, slash), k) ||
        !number(std::string_view(text).substr(slash + 1), n))
        throw std::invalid_argument("--shard '" + text + "': expected K/N, e.g. 0/8 (shard K of N, counted from 0)");
    if (n < 1 || k >= n)
        throw std::invalid_argument("--shard '" + text + "': shard " + std::to_string(k) + " of " + std::to_string(n) +
                                    " does not exist (0 <= K < N)");
    return {.shard = k, .shards = n};
}

}  // namespace s2d::cli
