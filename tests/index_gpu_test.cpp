// Word assignment on the GPU against the CPU, on real GALF features.
#include <algorithm>
#include <filesystem>
#include <random>

#include <gtest/gtest.h>

#include "engine/contours/contour_cpu.h"
#include "engine/features/galf.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/geometry/primitives.h"
#include "engine/geometry/mesh_io.h"
#include "tests/support/test_meshes.h"
#include "engine/index/assign_gpu.h"
#include "engine/index/score_gpu.h"
#include "tests/support/gpu_test.h"

namespace s2d {
namespace {

class IndexGpu : public testing::GpuTest {};

float squared_distance(const float* a, const float* b, int dims) {
    double s = 0.0;
    for (int i = 0; i < dims; ++i) s += double(a[i] - b[i]) * double(a[i] - b[i]);
    return float(s);
}

// How many GPU words differ from `expected`; each difference must be between two words equally
// near the feature within float rounding.
size_t differing_words(const index::Vocabulary& vocabulary, const std::vector<float>& values,
                       const std::vector<uint32_t>& expected, const std::vector<uint32_t>& gpu) {
    const int dims = vocabulary.dims;
    size_t differ = 0;
    for (size_t i = 0; i < std::min(expected.size(), gpu.size()); ++i) {
        if (expected[i] == gpu[i]) continue;
        ++differ;
        float de = squared_distance(&values[i * dims], &vocabulary.centroids[size_t(expected[i]) * dims], dims);
        float dg = squared_distance(&values[i * dims], &vocabulary.centroids[size_t(gpu[i]) * dims], dims);
        EXPECT_NEAR(de, dg, 1e-5f * std::max(de, 1e-3f)) << "feature " << i;
    }
    return differ;
}

TEST_F(IndexGpu, AssignmentMatchesCpu) {
    contours::ContourMesh vase = contours::prepare_contour_mesh(geometry::make_torus(1.0f, 0.35f, 64, 32));
    contours::ViewSphere sphere(40);
    contours::LineImages li = contours::render_contours_cpu(vase, sphere.frames(), contours::ContourParams{});
    features::GalfExtractor galf(320);
    std::vector<float> values;
    for (int v = 0; v < li.views; ++v) {
        features::LineImage im =
            features::skeletonize(features::normalize_image(features::LineImage(li.size, li.size, li.view(v))));
        features::GalfFeatures f = galf.extract(im);
        values.insert(values.end(), f.values.begin(), f.values.end());
    }
    index::Vocabulary vocabulary = index::train_vocabulary(values, 64, {.words = 300, .max_iterations = 5, .seed = 2});
    std::vector<uint32_t> cpu(values.size() / 64);
    for (size_t i = 0; i < cpu.size(); ++i) cpu[i] = index::nearest_word_reference(vocabulary, {&values[i * 64], 64});
    // The blocked CPU kernel agrees with the reference except at float-rounding ties.
    std::vector<uint32_t> blocked = index::assign_words(vocabulary, values);
    size_t blocked_differ = 0;
    for (size_t i = 0; i < cpu.size(); ++i) blocked_differ += blocked[i] != cpu[i];
    EXPECT_LE(blocked_differ, cpu.size() / 1000);
    index::WordAssignerGpu gpu_assigner(context(), vocabulary);
    std::vector<uint32_t> gpu = gpu_assigner.assign(values);
    ASSERT_EQ(gpu.size(), cpu.size());
    size_t differ = differing_words(vocabulary, values, cpu, gpu);
    // Against the CPU's own kernel, the words are identical: the shader does the AVX2 kernel's
    // arithmetic in its order (ties included). On lavapipe this is measured rather than built
    // in: Mesa 22.3 splits the shader's fma into a multiply and an add (its JIT code has
    // vmulps/vaddps), so a word could flip at a near-tie; none does on these features.
    size_t differ_from_kernel = 0;
    for (size_t i = 0; i < cpu.size(); ++i) differ_from_kernel += gpu[i] != blocked[i];
    if (index::assign_words_uses_fma()) {
        EXPECT_EQ(differ_from_kernel, 0u);
    }
    std::printf(
        "%zu features; GPU differs from the reference on %zu, from the CPU kernel on %zu; the kernel from the "
        "reference on %zu\n",
        cpu.size(), differ, differ_from_kernel, blocked_differ);
    EXPECT_LE(differ, cpu.size() / 1000);
    EXPECT_GT(cpu.size(), 5000u);
}

// Other feature sizes and a vocabulary of many uniform-buffer chunks (1,000 words of 32
// dimensions: 512 words a chunk, the last chunk part-filled, its last group padded).
TEST_F(IndexGpu, AssignmentMatchesCpuForOtherSizes) {
    std::mt19937 rng(11);
    std::uniform_real_distribution<float> u(0.0f, 1.0f);
    const int dims = 32;
    std::vector<float> values(size_t(6000) * dims);
    for (float& v : values) v = u(rng);
    index::Vocabulary vocabulary =
        index::train_vocabulary(values, dims, {.words = 1000, .max_iterations = 2, .seed = 3});
    ASSERT_EQ(vocabulary.size(), 1000);
    std::vector<uint32_t> cpu = index::assign_words(vocabulary, values);
    index::WordAssignerGpu gpu_assigner(context(), vocabulary);
    std::vector<uint32_t> gpu = gpu_assigner.assign(values);
    ASSERT_EQ(gpu.size(), cpu.size());
    size_t differ = differing_words(vocabulary, values, cpu, gpu);
    EXPECT_LE(differ, cpu.size() / 1000);
    // A word from every chunk wins somewhere, so no chunk was skipped.
    EXPECT_GT(*std::max_element(gpu.begin(), gpu.end()), 900u);
}

TEST_F(IndexGpu, AssignmentRefusesFeatureSizesItCannotHold) {
    index::Vocabulary vocabulary;
    vocabulary.dims = 6;
    vocabulary.centroids.assign(12, 0.0f);
    EXPECT_THROW(index::WordAssignerGpu(context(), vocabulary), std::invalid_argument);
}

// Histogram scoring on the GPU ranks as the CPU inverted index does, scores bit for bit, on
// the words of a real chair's contour drawings (testing::real_chair)
// and many random subsets of them (as a view of a large database has).
TEST_F(IndexGpu, HistogramScoringRanksAsTheInvertedIndex) {
    if (!context().has_float64()) GTEST_SKIP() << "the device has no 64-bit floats in shaders";
    const testing::NamedTestMesh chair = testing::real_chair();
    std::printf("drawn: %s\n", chair.name.c_str());
    const geometry::Mesh& mesh = chair.mesh;
    contours::ViewSphere sphere(42);
    contours::LineImages li =
        contours::render_contours_cpu(contours::prepare_contour_mesh(mesh), sphere.frames(), contours::ContourParams{});
    features::GalfExtractor galf(320);
    std::vector<std::vector<float>> per_view;
    std::vector<float> all;
    for (int v = 0; v < li.views; ++v) {
        features::GalfFeatures f = galf.extract(
            features::skeletonize(features::normalize_image(features::LineImage(li.size, li.size, li.view(v)))));
        per_view.push_back(f.values);
        all.insert(all.end(), f.values.begin(), f.values.end());
    }
    index::Vocabulary vocabulary = index::train_vocabulary(all, 64, {.words = 500, .max_iterations = 5, .seed = 4});
    std::vector<std::vector<uint32_t>> drawings;
    for (const auto& values : per_view) drawings.push_back(index::assign_words(vocabulary, values));
    std::mt19937 rng(9);
    while (drawings.size() < 6000) {  // three-quarter subsets of the real drawings
        std::vector<uint32_t> subset;
        for (uint32_t w : drawings[rng() % per_view.size()])
            if (rng() % 4 != 0) subset.push_back(w);
        drawings.push_back(subset);
    }
    index::WordStatistics stats;
    for (const auto& d : drawings) stats.add_image(std::span<const uint32_t>(d));
    std::vector<index::SparseHistogram> histograms;
    index::InvertedIndex cpu;
    for (uint32_t i = 0; i < drawings.size(); ++i) {
        histograms.push_back(index::tfidf_histogram(std::span<const uint32_t>(drawings[i]), stats));
        cpu.add(i, histograms.back());
    }
    index::HistogramScorerGpu gpu(context(), histograms);
    size_t compared = 0;
    for (size_t k = 0; k < 60; ++k) {
        const index::SparseHistogram& q = histograms[(k * 977) % histograms.size()];
        std::vector<index::Match> a = cpu.query(q, 25), b = gpu.query(q, 25);
        ASSERT_EQ(a.size(), b.size()) << "query " << k;
        for (size_t i = 0; i < a.size(); ++i) {
            EXPECT_EQ(a[i].image, b[i].image) << "query " << k << ", rank " << i;
            EXPECT_EQ(a[i].score, b[i].score) << "query " << k << ", rank " << i;
        }
        compared += a.size();
    }
    EXPECT_EQ(compared, 60u * 25u);
    // An empty query matches nothing, as on the CPU.
    EXPECT_TRUE(gpu.query(index::SparseHistogram{}, 5).empty());
}

}  // namespace
}  // namespace s2d
