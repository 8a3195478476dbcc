#include "ui/cli/bench/stages.h"

#include "ui/cli/bench/stage_input.h"

#include <algorithm>
#include <chrono>
#include <random>

#include "database/default_database.h"
#include "database/generator.h"
#include "database/view_build.h"
#include "engine/contours/contour_cpu.h"
#include "engine/contours/contour_mesh.h"
#include "engine/contours/contour_renderer.h"
#include "engine/contours/view_sphere.h"
#include "engine/features/describe.h"
#include "engine/features/feature_pass_gpu.h"
#include "engine/features/galf.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/geometry/primitives.h"
#include "engine/index/assign_gpu.h"
#include "engine/index/inverted_index.h"
#include "engine/index/score_gpu.h"
#include "engine/index/tfidf.h"
#include "engine/index/vocabulary.h"
#include "engine/index/word_search.h"
#include "engine/render/shaded_gpu.h"

namespace s2d::cli::bench {
namespace {

using Clock = std::chrono::steady_clock;

// Seconds per call of `f`: one warm-up call, then timed calls until `min_seconds` have passed
// (at least one); the fastest call counts, as the least disturbed by the rest of the machine.
template <typename F>
double seconds_per_call(F&& f, double min_seconds) {
    f();
    double best = 1e300, total = 0.0;
    do {
        auto t0 = Clock::now();
        f();
        double t = std::chrono::duration<double>(Clock::now() - t0).count();
        best = std::min(best, t);
        total += t;
    } while (total < min_seconds);
    return best;
}

// The vocabulary size of the paper; assignment cost depends on its size, not on how it was
// trained, so the words are the input's own features, jittered (as k-means would leave them).
constexpr int kWords = 2500;

index::Vocabulary jittered_vocabulary(const std::vector<float>& features, int dims) {
    std::mt19937 rng(7);
    std::normal_distribution<float> noise(0.0f, 0.01f);
    const size_t count = features.size() / size_t(dims);
    index::Vocabulary v;
    v.dims = dims;
    v.centroids.resize(size_t(kWords) * size_t(dims));
    for (int w = 0; w < kWords; ++w) {
        size_t src = rng() % count;
        for (int d = 0; d < dims; ++d) v.centroids[size_t(w) * dims + d] = features[src * dims + d] + noise(rng);
    }
    return v;
}

// The stage input with the words to assign it to.
struct Input : StageInput {
    index::Vocabulary vocabulary;
};

Input make_input(const BenchOptions& options, BenchReport& report) {
    Input in;
    static_cast<StageInput&>(in) = make_stage_input(options.quick ? 2 : 0, options.quick ? 42 : 169);
    report.input = in.description;
    in.vocabulary = jittered_vocabulary(in.features, in.feature_dims);
    return in;
}

}  // namespace

BenchReport run_bench(gpu::Context& context, const BenchOptions& options, const BenchProgress& progress) {
    BenchReport report;
    report.device = context.device_info().name;
    report.device_type = context.device_info().type;
    report.quick = options.quick;
    auto say = [&](const std::string& s) {
        if (progress) progress(s);
    };
    say("measuring the CPU's FMA peak");
    report.cpu_peak = measure_cpu_peak(options.quick ? 0.2 : 1.0);
    const double min_seconds = options.quick ? 0.0 : 1.0;
    say("drawing the input");
    Input in = make_input(options, report);
    const size_t images = in.normalized.size();

    {
        say("contours");
        StageResult s{"contours", "views", in.meshes.size() * in.views.size()};
        s.note = "suggestive contours, silhouettes and borders with hidden lines removed; CPU: views in parallel";
        contours::ContourParams params;
        s.cpu_per_s = double(s.items) / seconds_per_call(
                                            [&] {
                                                for (const contours::ContourMesh& m : in.meshes)
                                                    contours::render_contours_cpu(m, in.views, params);
                                            },
                                            min_seconds);
        contours::ContourRenderer renderer(context, params);
        std::vector<const contours::ContourMesh*> meshes;
        for (const contours::ContourMesh& m : in.meshes) meshes.push_back(&m);
        s.vulkan_per_s =
            double(s.items) / seconds_per_call([&] { renderer.render_all(meshes, in.views); }, min_seconds);
        s.note += "; Vulkan: graphics pipeline, a layer per view";
        report.stages.push_back(s);
        // The same drawings with the depth and the lines rasterised in compute.
        StageResult c = s;
        c.name = "contours-compute";
        c.note = "the same drawings; Vulkan: depth and lines rasterised by compute shaders (no graphics pipeline)";
        contours::ContourRenderer compute_renderer(context, params, contours::ViewBatching::Compute);
        c.vulkan_per_s =
            double(c.items) / seconds_per_call([&] { compute_renderer.render_all(meshes, in.views); }, min_seconds);
        report.stages.push_back(c);
    }
    {
        say("shaded pictures");
        // The studio's design picture (its design panel, 480 x 480) of the chair from every view.
        std::vector<render::ColoredMesh> coloured;
        for (size_t p = 0; p < in.parts.size(); ++p)
            coloured.push_back({&in.parts[p], render::label_color(in.labels[p])});
        StageResult s{"shaded", "pictures", in.views.size()};
        s.note =
            "the design panel's picture, 480 x 480, the chair's parts by label, single-sampled; CPU: shaded_cpu, views "
            "in parallel; "
            "Vulkan: 8 pictures a pass as tiles, one submission and read-back a pass, the meshes kept on the device";
        s.cpu_per_s = double(s.items) / seconds_per_call(
                                            [&] {
#pragma omp parallel for schedule(dynamic)
                                                for (long long v = 0; v < (long long)in.views.size(); ++v)
                                                    render::render_shaded(coloured, in.views[size_t(v)], 480);
                                            },
                                            min_seconds);
        render::ShadedRendererGpu gpu(context);
        std::vector<render::ShadedPicture> pictures;
        for (const contours::ViewFrame& v : in.views) pictures.push_back(render::shaded_framing(coloured, v));
        s.vulkan_per_s = double(s.items) /
                         seconds_per_call(
                             [&] {
                                 for (size_t first = 0; first < pictures.size(); first += 8)
                                     gpu.render_many({pictures.begin() + long(first),
                                                      pictures.begin() + long(std::min(first + 8, pictures.size()))},
                                                     480);
                             },
                             min_seconds);
        report.stages.push_back(s);
    }
    {
        say("orbiting a 100k-triangle design");
        // The design panel while orbiting: one 480 x 480 picture after another (each frame waits
        // for its picture), of six parts of 20,480 triangles each (icospheres, 122,880 in all).
        std::vector<geometry::Mesh> parts;
        for (int i = 0; i < 6; ++i) {
            parts.push_back(geometry::make_icosphere(0.3f, 5));
            for (glm::vec3& p : parts.back().positions)
                p += glm::vec3(0.5f * float(i % 3) - 0.5f, 0.6f * float(i / 3) - 0.3f, 0.0f);
        }
        std::vector<render::ColoredMesh> coloured;
        for (size_t p = 0; p < parts.size(); ++p)
            coloured.push_back({&parts[p], render::label_color("part" + std::to_string(p))});
        for (const VkSampleCountFlagBits samples : {VK_SAMPLE_COUNT_4_BIT, VK_SAMPLE_COUNT_1_BIT}) {
            const bool msaa = samples != VK_SAMPLE_COUNT_1_BIT;
            StageResult s{msaa ? "orbit" : "orbit-1x", "frames", in.views.size()};
            s.note = std::string(
                         "the design panel's picture of a 122,880-triangle design, 480 x 480, one at a time as frames "
                         "come; CPU: shaded_cpu ") +
                     "single-sampled; Vulkan: " + (msaa ? "4x multisampled" : "single-sampled") +
                     ", recorded and waited for, sampled where drawn (no read-back), as in the studio";
            s.cpu_per_s = double(s.items) / seconds_per_call(
                                                [&] {
                                                    for (const contours::ViewFrame& v : in.views)
                                                        render::render_shaded(coloured, v, 480);
                                                },
                                                min_seconds);
            render::ShadedRendererGpu gpu(context, samples);
            render::ShadedTarget target(context, 480, 1, 1, samples);
            s.vulkan_per_s =
                double(s.items) /
                seconds_per_call(
                    [&] {
                        for (const contours::ViewFrame& v : in.views) {
                            const std::vector<render::ShadedPicture> frame{render::shaded_framing(coloured, v)};
                            context.submit_and_wait([&](VkCommandBuffer cmd) {
                                gpu.record(cmd, target, frame, render::ShadedUse::Sampled);
                            });
                        }
                    },
                    min_seconds);
            report.stages.push_back(s);
        }
    }
    {
        say("thinning");
        StageResult s{"thinning", "images", images};
        s.note = "Zhang-Suen to convergence; CPU: images in parallel; Vulkan: the batch in one submission";
        s.cpu_per_s = double(images) / seconds_per_call(
                                           [&] {
                                               std::vector<features::LineImage> out(images);
#pragma omp parallel for schedule(dynamic)
                                               for (long long i = 0; i < (long long)images; ++i)
                                                   out[size_t(i)] = features::skeletonize(in.normalized[size_t(i)]);
                                           },
                                           min_seconds);
        features::SkeletonGpu gpu(context);
        s.vulkan_per_s = double(images) / seconds_per_call([&] { gpu.skeletonize(in.normalized); }, min_seconds);
        report.stages.push_back(s);
    }
    {
        say("Gabor filtering and descriptors");
        StageResult s{"gabor", "images", images};
        s.note =
            "4 orientations and 1024 64-d GALF descriptors an image; CPU: FFTW, images in parallel; Vulkan: VkFFT, 16 "
            "images a batch";
        features::GalfExtractor galf(320);
        s.cpu_per_s = double(images) / seconds_per_call(
                                           [&] {
                                               std::vector<features::GalfFeatures> out(images);
#pragma omp parallel for schedule(dynamic)
                                               for (long long i = 0; i < (long long)images; ++i)
                                                   out[size_t(i)] = galf.extract(in.thinned[size_t(i)]);
                                           },
                                           min_seconds);
        features::GalfGpu gpu(context, 320, {}, 16);
        s.vulkan_per_s = double(images) / seconds_per_call([&] { gpu.extract(in.thinned); }, min_seconds);
        report.stages.push_back(s);
    }
    {
        say("word assignment");
        const int dims = in.vocabulary.dims;
        const double features_per_image = double(in.features.size() / size_t(dims)) / double(images);
        StageResult s{"assign", "images", images};
        s.flops_per_item = features_per_image * kWords * dims * 2.0;
        // The CPU runs the build's exact pruned search (made once, as the build makes it); the
        // exhaustive search it replaced, and the share of the words the pruning still measures,
        // go in the note.
        const index::WordSearch search(in.vocabulary);
        std::vector<uint32_t> words(in.features.size() / size_t(dims));
        s.cpu_per_s = double(images) / seconds_per_call([&] { search.nearest(in.features, words); }, min_seconds);
        const double exhaustive_per_s =
            double(images) / seconds_per_call([&] { search.nearest_exhaustive(in.features, words); }, min_seconds);
        char note[200];
        std::snprintf(note, sizeof note,
                      "%d words, %d features an image; CPU: exact pruned search on every thread (%.0f%% of the words "
                      "measured; exhaustive %.0f images/s)",
                      kWords, int(features_per_image + 0.5), 100.0 * search.measured_block_fraction(in.features),
                      exhaustive_per_s);
        s.note = note;
        s.cpu_work_share =
            search.measured_block_fraction(in.features) + double(search.centre_blocks()) / double(search.blocks());
        index::WordAssignerGpu gpu(context, in.vocabulary);
        s.vulkan_per_s = double(images) / seconds_per_call([&] { gpu.assign(in.features); }, min_seconds);
        report.stages.push_back(s);
    }
    if (context.has_float64()) {
        say("histogram scoring");
        // The drawings' real words, and random three-quarter subsets of them up to the size of a
        // large view (a default database holds ~1,800 parts a view; 200,000 is a big collection).
        std::vector<uint32_t> all_words = index::assign_words(in.vocabulary, in.features);
        std::vector<std::vector<uint32_t>> drawings;
        size_t at = 0;
        for (size_t n : in.feature_counts) {
            drawings.emplace_back(all_words.begin() + std::ptrdiff_t(at), all_words.begin() + std::ptrdiff_t(at + n));
            at += n;
        }
        const size_t target = options.quick ? 20000 : 200000;
        std::mt19937 rng(5);
        while (drawings.size() < target) {
            std::vector<uint32_t> subset;
            for (uint32_t w : drawings[rng() % images])
                if (rng() % 4 != 0) subset.push_back(w);
            drawings.push_back(std::move(subset));
        }
        index::WordStatistics stats;
        for (const auto& d : drawings) stats.add_image(std::span<const uint32_t>(d));
        std::vector<index::SparseHistogram> histograms;
        index::InvertedIndex inverted;
        for (uint32_t i = 0; i < drawings.size(); ++i) {
            histograms.push_back(index::tfidf_histogram(std::span<const uint32_t>(drawings[i]), stats));
            inverted.add(i, histograms.back());
        }
        const size_t queries = 8;
        StageResult s{"score", "images", histograms.size() * queries};
        s.note = "TF-IDF cosine of a sketch against " + std::to_string(histograms.size()) +
                 " drawings, top 10, 8 queries; CPU: the inverted index, one thread; Vulkan: every drawing's dot "
                 "product, identical ranking";
        s.cpu_per_s = double(s.items) / seconds_per_call(
                                            [&] {
                                                for (size_t k = 0; k < queries; ++k)
                                                    inverted.query(histograms[k * 13], 10);
                                            },
                                            min_seconds);
        index::HistogramScorerGpu gpu(context, histograms);
        s.vulkan_per_s = double(s.items) / seconds_per_call(
                                               [&] {
                                                   for (size_t k = 0; k < queries; ++k)
                                                       gpu.query(histograms[k * 13], 10);
                                               },
                                               min_seconds);
        report.stages.push_back(s);
    }
    {
        say("thinning, Gabor and assignment together");
        StageResult s{"describe", "images", images};
        s.note =
            "a drawing to its words (thin, GALF, assign); CPU: images in parallel; Vulkan: the fused pass, one "
            "submission "
            "from the thinned images to the words (the host reads only thinning's convergence flags and the words)";
        features::Vocabularies vocabularies;
        vocabularies.fill(in.vocabulary);
        features::Describer cpu({}, &vocabularies);
        s.cpu_per_s = double(images) / seconds_per_call(
                                           [&] {
                                               std::vector<features::Words> out(images);
#pragma omp parallel for schedule(dynamic)
                                               for (long long i = 0; i < (long long)images; ++i)
                                                   out[size_t(i)] =
                                                       cpu.words(index::Term::Sketch, in.normalized[size_t(i)]);
                                           },
                                           min_seconds);
        features::FeatureBackendChoice all_vulkan;
        all_vulkan.thin.on_gpu = all_vulkan.gabor.on_gpu = all_vulkan.assign.on_gpu = true;
        features::Describer gpu({}, &vocabularies, {&context, all_vulkan});
        s.vulkan_per_s =
            double(images) / seconds_per_call([&] { gpu.words(index::Term::Sketch, in.normalized); }, min_seconds);
        // Where the fused pass's time goes, from one more run with its timestamps.
        if (!context.has_float64()) {
            s.note += "; this device lacks shaderFloat64, so its Vulkan stages ran one by one, not fused";
        } else {
            features::SkeletonGpu thin(context);
            features::GalfGpu gabor(context, in.normalized.front().width);
            index::WordAssignerGpu assign(context, in.vocabulary);
            features::FeaturePassGpu pass(context, thin, gabor);
            pass.run(in.normalized, assign);  // the first run compiles its pipelines
            pass.run(in.normalized, assign);
            s.note += "; its time for the " + std::to_string(images) + " images: " + pass.last_times().summary();
        }
        report.stages.push_back(s);

        // The same stages on Vulkan one after another, each reading its input from the host and
        // writing its output back: what the fused pass saves.
        StageResult staged{"describe-staged", "images", images};
        staged.note =
            "as describe, the Vulkan stages run separately, every intermediate back on the host (descriptors assembled "
            "there)";
        staged.cpu_per_s = s.cpu_per_s;
        features::Describer staged_gpu({}, &vocabularies, {&context, all_vulkan, /*fuse=*/false});
        staged.vulkan_per_s =
            double(images) /
            seconds_per_call([&] { staged_gpu.words(index::Term::Sketch, in.normalized); }, min_seconds);
        report.stages.push_back(staged);
    }
    {
        say("a database build both ways");
        database::GeneratorParams generator;
        generator.count = options.quick ? 6 : 12;
        database::Database db = database::build_default_database(generator);
        database::ViewBuildParams params;
        params.views = options.quick ? 12 : 42;
        params.vocabulary_words = 500;
        params.vocabulary_samples = 100000;
        params.kmeans_iterations = 5;
        size_t parts = 0;
        for (const database::Model& m : db.models) parts += m.parts.size();
        StageResult s{"build", "parts", parts};
        s.note = std::to_string(db.models.size()) + " generated models, " + std::to_string(params.views) +
                 " views a part, 500-word vocabularies: drawing, features, training and words, one cold run each way "
                 "(pipelines compiled in it, as a user's build does); Vulkan: every feature stage on the device";
        auto time_once = [&](const database::ViewBuildBackends& backends) {
            auto t0 = Clock::now();
            database::build_view_data(db.models, params, {}, {}, nullptr, backends);
            return std::chrono::duration<double>(Clock::now() - t0).count();
        };
        s.cpu_per_s = double(parts) / time_once({});
        s.vulkan_per_s = double(parts) / time_once({gpu::Backend::Vulkan, &context});
        report.stages.push_back(s);
    }
    return report;
}

}  // namespace s2d::cli::bench
