// s2d features IMAGE.png|STROKES.json|STROKES.svg --out DIR: every stage of the matching features of one line
// drawing, as pictures: the normalised image, its skeleton, the Gabor responses, the centre
// window, and which visual word each keypoint got.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <memory>

#include "engine/features/feature_backend.h"
#include "engine/features/describe.h"
#include "engine/features/galf.h"
#include "ui/cli/config.h"
#include "engine/geometry/primitives.h"
#include "engine/image/png.h"
#include "engine/index/vocabulary.h"
#include "engine/index/vocabulary_file.h"
#include "ui/cli/builtin_meshes.h"
#include "ui/cli/commands.h"

namespace s2d::cli {
namespace {

struct FeaturesOptions {
    std::string input;
    std::string out;
    std::string vocab;
    std::string vocab_out;
    std::string backend = "cpu";
    features::NormalizeParams normalize;
    features::GalfParams galf;
};

// A small vocabulary from the contour drawings of the builtin meshes, for when no vocabulary
// file is given: enough to show what word assignment does, deterministic.
index::Vocabulary demo_vocabulary(const features::Describer& describer) {
    std::vector<float> values;
    contours::ViewSphere sphere(24);
    for (const std::string& name : builtin_names())
        for (const features::LineImage& drawing : describer.draw(*builtin_mesh(name), sphere.frames())) {
            features::GalfFeatures f = describer.features(drawing);
            values.insert(values.end(), f.values.begin(), f.values.end());
        }
    return index::train_vocabulary(values, describer.params().galf.dims(),
                                   {.words = 64, .max_iterations = 15, .seed = 1});
}

// A response map (on the coarser response grid) shown at the image's size, darker = stronger.
image::Image8 response_picture(const std::vector<float>& map, int response_size, int size) {
    float peak = *std::max_element(map.begin(), map.end());
    image::Image8 out(size, size, 1);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x) {
            float v = map[size_t(y * response_size / size) * response_size + size_t(x * response_size / size)];
            *out.at(x, y) = uint8_t(255.0f - 255.0f * (peak > 0.0f ? v / peak : 0.0f));
        }
    return out;
}

image::Image8 words_picture(const features::LineImage& skeleton, const features::GalfFeatures& f,
                            const std::vector<uint32_t>& words, int grid) {
    const int size = skeleton.width;
    image::Image8 out(size, size, 3, 255);
    for (int y = 0; y < size; ++y)
        for (int x = 0; x < size; ++x)
            if (skeleton.at(x, y)) std::fill_n(out.at(x, y), 3, uint8_t(170));
    for (size_t k = 0; k < f.count(); ++k) {
        int gx = int(f.keypoints[k]) % grid, gy = int(f.keypoints[k]) / grid;
        int cx = int(features::keypoint_coordinate(gx, grid, size)),
            cy = int(features::keypoint_coordinate(gy, grid, size));
        uint32_t h = words[k] * 2654435761u;  // a colour per word
        uint8_t rgb[3] = {uint8_t(40 + (h >> 8) % 200), uint8_t(40 + (h >> 16) % 200), uint8_t(40 + (h >> 24) % 200)};
        for (int dy = -2; dy <= 2; ++dy)
            for (int dx = -2; dx <= 2; ++dx) {
                int x = cx + dx, y = cy + dy;
                if (x >= 0 && y >= 0 && x < size && y < size) std::copy(rgb, rgb + 3, out.at(x, y));
            }
    }
    return out;
}

int run(const FeaturesOptions& o, const GlobalOptions& global) {
    std::filesystem::path out_dir(o.out);
    prepare_output_dir(out_dir);

    features::DescribeParams params;
    params.normalize = o.normalize;
    params.galf = o.galf;
    features::Vocabularies vocabularies;
    index::Vocabulary& vocabulary = vocabularies[size_t(index::Term::Sketch)];
    features::Describer cpu(params, &vocabularies);
    features::LineImage normalized = cpu.normalize_file(o.input);
    if (!o.vocab.empty()) {
        vocabulary = index::read_vocabulary(o.vocab);
        if (vocabulary.dims != o.galf.dims())
            throw std::runtime_error(o.vocab + ": vocabulary has " + std::to_string(vocabulary.dims) +
                                     "-d words, features are " + std::to_string(o.galf.dims()) + "-d");
    } else {
        std::printf("no --vocab given: training a 64-word demonstration vocabulary on the builtin meshes' contours\n");
        vocabulary = demo_vocabulary(cpu);
    }
    if (!o.vocab_out.empty()) index::write_vocabulary(o.vocab_out, vocabulary);

    // The words through the backends chosen for each stage (for one image, "auto" spends far
    // longer measuring than working; it is there to show what a long job would pick). The
    // pictures of the stages come from the CPU path, which the GPU path matches (thinning
    // bit-identical, responses within 1e-4: tests/features_test).
    const gpu::Backend requested = gpu::parse_backend(o.backend);
    std::unique_ptr<gpu::Context> context =
        gpu::open_device_for(requested, context_options_from_environment(global.device), "the feature stages");
    features::FeatureBackendChoice choice =
        features::choose_feature_backends(requested, context.get(), {normalized}, vocabulary);
    std::printf("backends: %s\n", choice.summary().c_str());
    features::Describer describer(params, &vocabularies, {context.get(), choice});
    features::Words narrow_words =
        describer.words(index::Term::Sketch, std::vector<features::LineImage>{normalized}).front();
    std::vector<uint32_t> words(narrow_words.begin(), narrow_words.end());
    features::LineImage skeleton = cpu.thin(normalized);
    std::vector<std::vector<float>> maps = cpu.galf().responses(skeleton);
    features::GalfFeatures f = cpu.galf().describe(skeleton, maps);
    const features::GalfExtractor& galf = cpu.galf();

    auto mask = [](const features::LineImage& im) { return image::mask_to_drawing(im.pixels, im.width); };
    std::vector<image::Image8> stages;  // in the order of the overview
    auto emit = [&](const std::string& name, image::Image8 picture) {
        image::write_png(out_dir / name, picture);
        stages.push_back(std::move(picture));
    };
    emit("normalized.png", mask(normalized));
    emit("skeleton.png", mask(skeleton));
    for (size_t i = 0; i < maps.size(); ++i)
        emit("gabor_" + std::to_string(i) + ".png", response_picture(maps[i], galf.response_size(), o.normalize.size));
    emit("centre_window.png", mask(cpu.detail_window(normalized)));
    emit("words.png", words_picture(skeleton, f, words, o.galf.grid));
    image::write_png(out_dir / "overview.png", image::tile_row_major(stages, 4, 4));

    std::vector<uint32_t> distinct = words;
    std::sort(distinct.begin(), distinct.end());
    distinct.erase(std::unique(distinct.begin(), distinct.end()), distinct.end());
    std::printf(
        "%s: %zu line pixels normalised, %zu after thinning; %zu features (%d empty patches dropped), %zu distinct "
        "words of %d\n",
        o.input.c_str(), normalized.line_pixels(), skeleton.line_pixels(), f.count(), f.empty_patches, distinct.size(),
        vocabulary.size());
    std::printf("wrote normalized.png skeleton.png gabor_0..%zu.png centre_window.png words.png overview.png to %s\n",
                maps.size() - 1, out_dir.string().c_str());
    return 0;
}

}  // namespace

void add_features_command(CLI::App& app, const GlobalOptions& global, Action& action) {
    auto o = std::make_shared<FeaturesOptions>();
    CLI::App* cmd =
        app.add_subcommand("features", "Show every stage of the matching features of a drawing or stroke file");
    cmd->add_option("input", o->input, "PNG line drawing, an s2d stroke file (.json) or SVG stroke paths (.svg)")
        ->required()
        ->check(CLI::ExistingFile);
    cmd->add_option("--out", o->out, "output folder")->required();
    cmd->add_option("--vocab", o->vocab, "vocabulary file (.s2dv); default: a small demonstration vocabulary");
    cmd->add_option("--vocab-out", o->vocab_out, "also save the vocabulary used");
    cmd->add_option("--size", o->normalize.size, "normalised image size")->capture_default_str();
    cmd->add_option("--margin", o->normalize.margin, "normalisation margin (fraction of the size)")
        ->capture_default_str();
    cmd->add_option("--peak-frequency", o->galf.peak_frequency, "Gabor peak frequency (cycles/pixel)")
        ->capture_default_str();
    cmd->add_option("--line-width", o->galf.line_width, "Gabor line width (cycles/pixel)")->capture_default_str();
    cmd->add_option("--bandwidth-ratio", o->galf.bandwidth_ratio, "Gabor bandwidth / peak frequency")
        ->capture_default_str();
    cmd->add_option("--feature-size", o->galf.feature_size, "patch side / image side")->capture_default_str();
    cmd->add_option("--grid", o->galf.grid, "keypoints per side")->capture_default_str();
    cmd->add_option("--backend", o->backend, "cpu, vulkan, or auto (measure both and pick the faster per stage)")
        ->capture_default_str();
    cmd->callback([o, &global, &action] { action = [o, &global] { return run(*o, global); }; });
}

}  // namespace s2d::cli
