// Throughput of the feature stages on the input `s2d bench` uses (ui/cli/bench/stage_input: the
// default collection's first chair, every part from 169 views), each GPU stage beside its CPU
// path, device named:
//   thinning, Gabor responses, descriptors, word assignment (2500 words), the three together;
//   one sketch query against 200,000 indexed images; vocabulary training.
//
//   build/bench/features_bench [--benchmark_filter=...]
// Training on 1,000,000 features is opt-in: --benchmark_filter=train_1M.
#include <chrono>
#include <filesystem>
#include <random>
#include <sys/resource.h>

#include <benchmark/benchmark.h>

#include "engine/contours/contour_cpu.h"
#include "engine/features/galf.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/geometry/mesh_io.h"
#include "engine/geometry/primitives.h"
#include "engine/index/assign_gpu.h"
#include "engine/index/inverted_index.h"
#include "engine/index/tfidf.h"
#include "engine/index/vocabulary.h"
#include "engine/index/word_search.h"
#include "ui/cli/bench/stage_input.h"

namespace {

using namespace s2d;
using Clock = std::chrono::steady_clock;

gpu::Context& context() {
    static gpu::Context c{gpu::ContextOptions{}};
    return c;
}

const cli::bench::StageInput& input() {
    static const cli::bench::StageInput in = cli::bench::make_stage_input(0, 169);
    return in;
}

// The normalised (not yet thinned) contour views.
const std::vector<features::LineImage>& images() { return input().normalized; }
const std::vector<features::LineImage>& skeletons() { return input().thinned; }
const std::vector<float>& all_features() { return input().features; }

const features::GalfExtractor& galf() {
    static features::GalfExtractor g(320);
    return g;
}

// 2500 words trained on the corpus by k-means (a few iterations): the pruned search's cost
// depends on how features sit among the words, so jittered features would not do.
const index::Vocabulary& vocabulary() {
    static index::Vocabulary v =
        index::train_vocabulary(all_features(), 64, {.words = 2500, .max_iterations = 5, .seed = 1});
    return v;
}

const index::WordSearch& word_search() {
    static index::WordSearch s(vocabulary());
    return s;
}

void per_image(benchmark::State& state, size_t images_per_iteration) {
    state.counters["images/s"] =
        benchmark::Counter(double(images_per_iteration), benchmark::Counter::kIsIterationInvariantRate);
}

void BM_thin_cpu(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<features::LineImage> out(images().size());
#pragma omp parallel for schedule(dynamic)
        for (int i = 0; i < int(images().size()); ++i) out[size_t(i)] = features::skeletonize(images()[size_t(i)]);
        benchmark::DoNotOptimize(out.data());
    }
    per_image(state, images().size());
}

void BM_thin_vulkan(benchmark::State& state) {
    features::SkeletonGpu gpu(context());
    gpu.skeletonize(images());
    for (auto _ : state) benchmark::DoNotOptimize(gpu.skeletonize(images()).data());
    per_image(state, images().size());
}

void BM_gabor_cpu(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<std::vector<std::vector<float>>> maps(skeletons().size());
#pragma omp parallel for schedule(dynamic)
        for (int i = 0; i < int(skeletons().size()); ++i) maps[size_t(i)] = galf().responses(skeletons()[size_t(i)]);
        benchmark::DoNotOptimize(maps.data());
    }
    per_image(state, skeletons().size());
}

void BM_gabor_vulkan(benchmark::State& state) {
    features::GalfGpu gpu(context(), 320, {}, 16);
    gpu.responses(skeletons());
    double gpu_ms = 0.0;
    for (auto _ : state) {
        benchmark::DoNotOptimize(gpu.responses(skeletons()).data());
        gpu_ms += gpu.last_gpu_ms();
    }
    per_image(state, skeletons().size());
    state.counters["gpu_ms"] = gpu_ms / double(state.iterations());
}

void BM_describe_cpu(benchmark::State& state) {
    std::vector<std::vector<std::vector<float>>> maps;
    for (const auto& s : skeletons()) maps.push_back(galf().responses(s));
    for (auto _ : state) {
        std::vector<features::GalfFeatures> out(skeletons().size());
#pragma omp parallel for schedule(dynamic)
        for (int i = 0; i < int(skeletons().size()); ++i)
            out[size_t(i)] = galf().describe(skeletons()[size_t(i)], maps[size_t(i)]);
        benchmark::DoNotOptimize(out.data());
    }
    per_image(state, skeletons().size());
}

// The build's search (exact, pruned), and the exhaustive one it replaced: the same words.
void BM_assign_cpu(benchmark::State& state) {
    std::vector<uint32_t> words(all_features().size() / 64);
    for (auto _ : state) word_search().nearest(all_features(), words);
    per_image(state, skeletons().size());
    state.counters["features"] = double(all_features().size() / 64);
    state.counters["measured share"] = word_search().measured_block_fraction(all_features());
}

void BM_assign_cpu_exhaustive(benchmark::State& state) {
    std::vector<uint32_t> words(all_features().size() / 64);
    for (auto _ : state) word_search().nearest_exhaustive(all_features(), words);
    per_image(state, skeletons().size());
}

void BM_assign_vulkan(benchmark::State& state) {
    index::WordAssignerGpu gpu(context(), vocabulary());
    gpu.assign(all_features());
    for (auto _ : state) benchmark::DoNotOptimize(gpu.assign(all_features()).data());
    per_image(state, skeletons().size());
}

// Thinning + GALF + word assignment of every image, each image on one thread (2 at once).
void BM_end_to_end_cpu(benchmark::State& state) {
    for (auto _ : state) {
        std::vector<std::vector<uint32_t>> words(images().size());
#pragma omp parallel for schedule(dynamic)
        for (int i = 0; i < int(images().size()); ++i) {
            features::GalfFeatures f = galf().extract(features::skeletonize(images()[size_t(i)]));
            // One image per thread: the assignment inside runs serially (no nested parallelism).
            std::vector<uint32_t> w(f.count());
            word_search().nearest(f.values, w);
            words[size_t(i)] = std::move(w);
        }
        benchmark::DoNotOptimize(words.data());
    }
    per_image(state, images().size());
}

// 200,000 indexed images: the corpus' real histograms, each re-drawn as a random subset of its
// words (so postings have realistic lengths), then one sketch-like query: a contour view
// through normalise, thin, GALF, assign, TF-IDF and the inverted index.
struct QueryFixture {
    index::WordStatistics stats;
    index::InvertedIndex index;
    std::vector<std::vector<uint32_t>> base;
};

QueryFixture& query_fixture() {
    static QueryFixture q = [] {
        QueryFixture out;
        for (const auto& s : skeletons())
            out.base.push_back(index::assign_words(vocabulary(), galf().extract(s).values));
        std::mt19937 rng(3);
        std::vector<std::vector<uint32_t>> drawn;
        for (int i = 0; i < 200000; ++i) {
            const auto& src = out.base[size_t(i) % out.base.size()];
            std::vector<uint32_t> w;
            for (uint32_t x : src)
                if (rng() % 4 != 0) w.push_back(x);
            out.stats.add_image(w);
            drawn.push_back(std::move(w));
        }
        for (size_t i = 0; i < drawn.size(); ++i)
            out.index.add(uint32_t(i), index::tfidf_histogram(drawn[i], out.stats));
        return out;
    }();
    return q;
}

void BM_query_200k_inverted(benchmark::State& state) {
    QueryFixture& q = query_fixture();
    size_t k = 0;
    for (auto _ : state) {
        const features::LineImage& im = images()[(k++ * 37) % images().size()];
        features::GalfFeatures f = galf().extract(features::skeletonize(im));
        index::SparseHistogram h = index::tfidf_histogram(index::assign_words(vocabulary(), f.values), q.stats);
        benchmark::DoNotOptimize(q.index.query(h, 10).data());
    }
}

void BM_query_200k_lookup_only(benchmark::State& state, bool brute) {
    QueryFixture& q = query_fixture();
    std::vector<index::SparseHistogram> queries;
    for (size_t i = 0; i < 16; ++i) queries.push_back(index::tfidf_histogram(q.base[i * 9], q.stats));
    size_t k = 0;
    for (auto _ : state) {
        const index::SparseHistogram& h = queries[k++ % queries.size()];
        benchmark::DoNotOptimize((brute ? q.index.brute_force(h, 10) : q.index.query(h, 10)).data());
    }
}

void train(benchmark::State& state, size_t count) {
    std::mt19937 rng(5);
    std::normal_distribution<float> n(0.0f, 0.01f);
    const std::vector<float>& f = all_features();
    std::vector<float> sample(count * 64);
    for (size_t i = 0; i < count; ++i) {
        size_t src = rng() % (f.size() / 64);
        for (int d = 0; d < 64; ++d) sample[i * 64 + d] = f[src * 64 + d] + n(rng);
    }
    for (auto _ : state) {
        index::KMeansReport report;
        index::Vocabulary v =
            index::train_vocabulary(sample, 64, {.words = 2500, .max_iterations = 10, .seed = 1}, &report);
        benchmark::DoNotOptimize(v.centroids.data());
        state.counters["iterations"] = double(report.inertia.size());
    }
    rusage usage{};
    getrusage(RUSAGE_SELF, &usage);
    state.counters["peak_rss_MB"] = double(usage.ru_maxrss) / 1024.0;
}

}  // namespace

int main(int argc, char** argv) {
    // Training on a million features takes minutes: only when asked for by name. (Read before
    // Initialize, which consumes the --benchmark_filter flag.)
    bool asked = false, filtered = false;
    for (int i = 1; i < argc; ++i) {
        asked |= std::string(argv[i]).find("train_1M") != std::string::npos;
        filtered |= std::string(argv[i]).starts_with("--benchmark_filter");
    }
    benchmark::Initialize(&argc, argv);
    benchmark::AddCustomContext("vulkan_device", context().device_info().name);
    // Build every fixture before the clock starts.
    images();
    skeletons();
    galf();
    all_features();
    vocabulary();
    word_search();
    auto ms = [](benchmark::internal::Benchmark* b) { b->Unit(benchmark::kMillisecond)->MinTime(0.5)->UseRealTime(); };
    ms(benchmark::RegisterBenchmark("thin/cpu", BM_thin_cpu));
    ms(benchmark::RegisterBenchmark("thin/vulkan", BM_thin_vulkan));
    ms(benchmark::RegisterBenchmark("gabor/cpu_fftw", BM_gabor_cpu));
    ms(benchmark::RegisterBenchmark("gabor/vulkan_vkfft", BM_gabor_vulkan));
    ms(benchmark::RegisterBenchmark("describe/cpu", BM_describe_cpu));
    ms(benchmark::RegisterBenchmark("assign_2500/cpu", BM_assign_cpu));
    ms(benchmark::RegisterBenchmark("assign_2500/cpu_exhaustive", BM_assign_cpu_exhaustive));
    ms(benchmark::RegisterBenchmark("assign_2500/vulkan", BM_assign_vulkan));
    ms(benchmark::RegisterBenchmark("thin+galf+assign/cpu", BM_end_to_end_cpu));
    ms(benchmark::RegisterBenchmark("query_200k/full_sketch_query", BM_query_200k_inverted));
    ms(benchmark::RegisterBenchmark("query_200k/inverted_lookup", BM_query_200k_lookup_only, false));
    ms(benchmark::RegisterBenchmark("query_200k/brute_force_lookup", BM_query_200k_lookup_only, true));
    benchmark::RegisterBenchmark("train_100k/cpu", train, size_t(100000))
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime();
    benchmark::RegisterBenchmark("train_1M/cpu", train, size_t(1000000))
        ->Unit(benchmark::kSecond)
        ->Iterations(1)
        ->UseRealTime();
    // A filter of the user's own is theirs to keep; without one, all but train_1M.
    if (!asked && !filtered)
        benchmark::RunSpecifiedBenchmarks(new benchmark::ConsoleReporter, "-train_1M");
    else
        benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
}
