// Visual vocabularies, TF-IDF and the inverted index, on features of real contour images.
#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>

#include "engine/contours/contour_cpu.h"
#include "engine/features/galf.h"
#include "engine/features/normalize.h"
#include "engine/features/skeleton.h"
#include "engine/geometry/primitives.h"
#include "engine/index/inverted_index.h"
#include "engine/index/tfidf.h"
#include "engine/index/vocabulary.h"
#include "engine/index/word_search.h"

namespace s2d {
namespace {

using features::LineImage;

// Contour images of a dozen procedural shapes from all 169 views (2028 images), normalised
// and thinned, with their GALF features: a small corpus made by the test itself.
struct Corpus {
    std::vector<LineImage> images;
    std::vector<features::GalfFeatures> features;
};

const Corpus& corpus() {
    static Corpus c = [] {
        std::vector<geometry::Mesh> meshes;
        std::mt19937 rng(11);
        std::uniform_real_distribution<float> u(0.0f, 1.0f);
        for (int i = 0; i < 6; ++i) {
            std::vector<glm::vec2> profile;
            float a = 0.15f + 0.3f * u(rng), b = 0.1f + 0.2f * u(rng), f = 2.0f + 6.0f * u(rng);
            for (int k = 0; k <= 48; ++k) {
                float t = float(k) / 48.0f;
                profile.push_back({a + b * std::sin(f * t + 3.0f * u(rng) * 0.1f), -1.0f + 2.0f * t});
            }
            meshes.push_back(geometry::make_revolution(profile, 48));
        }
        for (int i = 0; i < 3; ++i) meshes.push_back(geometry::make_torus(1.0f, 0.2f + 0.15f * float(i), 64, 32));
        for (int i = 0; i < 3; ++i)
            meshes.push_back(geometry::make_box({-1, -0.2f - 0.3f * float(i), -0.5f}, {1, 0.5f, 0.5f}, 4));
        contours::ViewSphere sphere(169);
        Corpus out;
        features::GalfExtractor galf(320);
        std::vector<contours::LineImages> drawn;
        for (const geometry::Mesh& m : meshes)
            drawn.push_back(contours::render_contours_cpu(contours::prepare_contour_mesh(m), sphere.frames(),
                                                          contours::ContourParams{}));
        const int views = sphere.size();
        out.images.resize(drawn.size() * size_t(views));
        out.features.resize(out.images.size());
#pragma omp parallel for schedule(dynamic)
        for (int i = 0; i < int(out.images.size()); ++i) {
            const contours::LineImages& li = drawn[size_t(i / views)];
            out.images[size_t(i)] =
                features::skeletonize(features::normalize_image(LineImage(li.size, li.size, li.view(i % views))));
            out.features[size_t(i)] = galf.extract(out.images[size_t(i)]);
        }
        return out;
    }();
    return c;
}

struct Trained {
    index::Vocabulary vocabulary;
    index::KMeansReport report;
    index::WordStatistics stats;
    std::vector<index::SparseHistogram> histograms;
};

const Trained& trained() {
    static Trained t = [] {
        const Corpus& c = corpus();
        std::vector<float> sample;
        for (size_t i = 0; i < c.features.size(); i += 3)
            sample.insert(sample.end(), c.features[i].values.begin(), c.features[i].values.end());
        Trained out;
        out.vocabulary =
            index::train_vocabulary(sample, 64, {.words = 200, .max_iterations = 12, .seed = 3}, &out.report);
        std::vector<std::vector<uint32_t>> words;
        for (const auto& f : c.features) {
            words.push_back(index::assign_words(out.vocabulary, f.values));
            out.stats.add_image(words.back());
        }
        for (const auto& w : words) out.histograms.push_back(index::tfidf_histogram(w, out.stats));
        return out;
    }();
    return t;
}

TEST(Vocabulary, KMeansInertiaDecreasesMonotonically) {
    const Trained& t = trained();
    ASSERT_GE(t.report.inertia.size(), 3u);
    for (size_t i = 1; i < t.report.inertia.size(); ++i)
        EXPECT_LE(t.report.inertia[i], t.report.inertia[i - 1]) << "iteration " << i;
    EXPECT_EQ(t.vocabulary.size(), 200);
}

TEST(Vocabulary, TrainingIsDeterministicAndAssignmentIsNearest) {
    std::mt19937 rng(5);
    std::normal_distribution<float> n;
    std::vector<float> x(3000 * 8);
    for (float& v : x) v = n(rng);
    index::Vocabulary a = index::train_vocabulary(x, 8, {.words = 20, .max_iterations = 8, .seed = 9});
    index::Vocabulary b = index::train_vocabulary(x, 8, {.words = 20, .max_iterations = 8, .seed = 9});
    EXPECT_EQ(a.centroids, b.centroids);
    std::vector<uint32_t> w = index::assign_words(a, x);
    for (size_t i = 0; i < 3000; i += 37) {
        auto d = [&](int c) {
            float s = 0;
            for (int k = 0; k < 8; ++k)
                s += (x[i * 8 + k] - a.centroids[size_t(c) * 8 + k]) * (x[i * 8 + k] - a.centroids[size_t(c) * 8 + k]);
            return s;
        };
        for (int c = 0; c < 20; ++c) EXPECT_LE(d(int(w[i])), d(c));
    }
    EXPECT_THROW(index::train_vocabulary(std::vector<float>(8 * 5), 8, {.words = 20}), std::invalid_argument);
}

// The pruned search must give the exhaustive search's words exactly, on the features it is
// made for (real drawings) and on inputs made to break it: ties, duplicated words, features
// sitting on a word, vocabularies smaller than a block or not a whole number of blocks.
TEST(WordSearch, PrunedSearchGivesTheExhaustiveWordsOnRealDrawings) {
    const Corpus& c = corpus();
    // The vocabulary from every fifth drawing; the searches compared on every fourth (176,828
    // features: all 707,101 took 80 s of the ASan job's 197 s for this program; a quarter of
    // the drawings still covers every shape and view kind the corpus has).
    std::vector<float> all, sample;
    for (size_t i = 0; i < c.features.size(); ++i) {
        if (i % 4 == 0) all.insert(all.end(), c.features[i].values.begin(), c.features[i].values.end());
        if (i % 5 == 0) sample.insert(sample.end(), c.features[i].values.begin(), c.features[i].values.end());
    }
    index::Vocabulary v = index::train_vocabulary(sample, 64, {.words = 800, .max_iterations = 4, .seed = 7});
    index::WordSearch search(v);
    const size_t n = all.size() / 64;
    std::vector<uint32_t> pruned(n), exhaustive(n);
    search.nearest(all, pruned);
    search.nearest_exhaustive(all, exhaustive);
    size_t differ = 0;
    for (size_t i = 0; i < n; ++i) differ += pruned[i] != exhaustive[i];
    EXPECT_EQ(differ, 0u) << "of " << n << " features";
    // Against the plain definition: the word found is as near as any (within float rounding).
    for (size_t i = 0; i < n; i += 97) {
        float reference_distance;
        index::nearest_word_reference(v, std::span<const float>(all).subspan(i * 64, 64), &reference_distance);
        float d = 0.0f;
        for (int k = 0; k < 64; ++k)
            d += (all[i * 64 + size_t(k)] - v.centroids[size_t(pruned[i]) * 64 + size_t(k)]) *
                 (all[i * 64 + size_t(k)] - v.centroids[size_t(pruned[i]) * 64 + size_t(k)]);
        EXPECT_LE(d, reference_distance + 1e-5f) << "feature " << i;
    }
    // It prunes: most blocks are never measured (0.12 on the default database's words).
    double fraction = search.measured_block_fraction(all);
    EXPECT_LT(fraction, 0.5);
    std::printf("[ measured ] %zu features, 800 words: %.1f%% of the blocks measured\n", n, 100.0 * fraction);
}

TEST(WordSearch, TiesDuplicatesAndOddSizesGiveTheExhaustiveWords) {
    std::mt19937 rng(17);
    std::normal_distribution<float> normal;
    for (int words : {1, 5, 16, 17, 47, 300}) {
        for (int dims : {3, 8, 64}) {
            index::Vocabulary v;
            v.dims = dims;
            for (int w = 0; w < words; ++w)
                for (int d = 0; d < dims; ++d) v.centroids.push_back(normal(rng));
            // Duplicated words: the lower index must win.
            if (words > 4)
                for (int d = 0; d < dims; ++d) v.centroids[size_t(3 * dims + d)] = v.centroids[size_t(1 * dims + d)];
            std::vector<float> x;
            for (int i = 0; i < 400; ++i)
                for (int d = 0; d < dims; ++d) x.push_back(normal(rng));
            // Features on a word, halfway between two words, on a duplicated word, at zero.
            for (int w = 0; w < words; w += 3)
                x.insert(x.end(), v.centroids.begin() + w * dims, v.centroids.begin() + (w + 1) * dims);
            // Halfway points: rounding decides them, so any difference in the arithmetic of the
            // scores between the pruned and the exhaustive kernels shows here.
            for (int step : {1, 7})
                for (int w = 0; w + step < words; ++w)
                    for (int d = 0; d < dims; ++d)
                        x.push_back(0.5f *
                                    (v.centroids[size_t(w * dims + d)] + v.centroids[size_t((w + step) * dims + d)]));
            x.insert(x.end(), size_t(dims), 0.0f);
            index::WordSearch search(v);
            const size_t n = x.size() / size_t(dims);
            std::vector<uint32_t> pruned(n), exhaustive(n);
            search.nearest(x, pruned);
            search.nearest_exhaustive(x, exhaustive);
            EXPECT_EQ(pruned, exhaustive) << words << " words of " << dims << " dimensions";
            if (words > 4) {
                std::vector<float> on_duplicate(v.centroids.begin() + 3 * dims, v.centroids.begin() + 4 * dims);
                std::vector<uint32_t> w(1);
                search.nearest(on_duplicate, w);
                EXPECT_EQ(w[0], 1u) << "a duplicated word goes to the lower index";
            }
        }
    }
    EXPECT_THROW(index::WordSearch(index::Vocabulary{}), std::invalid_argument);
}

TEST(TfIdf, FollowsThePapersFormula) {
    index::WordStatistics stats;
    std::vector<uint32_t> a = {0, 0, 1}, b = {1, 2, 2, 2};
    stats.add_image(a);
    stats.add_image(b);  // N = 7, N_0 = 2, N_1 = 2, N_2 = 3
    index::SparseHistogram h = index::tfidf_histogram(a, stats);
    ASSERT_EQ(h.words, (std::vector<uint32_t>{0, 1}));
    EXPECT_NEAR(h.weights[0], (2.0 / 3.0) * std::log(7.0 / 2.0), 1e-6);
    EXPECT_NEAR(h.weights[1], (1.0 / 3.0) * std::log(7.0 / 2.0), 1e-6);
    EXPECT_NEAR(index::cosine_similarity(h, h), 1.0, 1e-12);
    EXPECT_EQ(index::cosine_similarity(h, index::SparseHistogram{}), 0.0);
}

TEST(TfIdf, BatchBuilderGivesExactlyTheSameHistograms) {
    // Few and many distinct words (the builder sorts the first, scans its table for the second),
    // and a word never seen in training.
    std::mt19937 rng(5);
    index::WordStatistics stats;
    std::vector<std::vector<uint16_t>> images;
    for (int i = 0; i < 60; ++i) {
        std::vector<uint16_t> w(size_t(1 + rng() % (i % 2 ? 400 : 8)));
        for (auto& x : w) x = uint16_t(rng() % 300);
        images.push_back(w);
        if (i < 50) stats.add_image(std::span<const uint16_t>(w));
    }
    images.push_back({299, 299, 1000});
    index::HistogramBuilder build(stats);
    for (const auto& w : images) {
        index::SparseHistogram a = index::tfidf_histogram(std::span<const uint16_t>(w), stats), b = build(w);
        ASSERT_EQ(a.words, b.words);
        ASSERT_EQ(a.weights, b.weights);
        ASSERT_EQ(a.norm, b.norm);
    }
}

TEST(InvertedIndex, IdenticalImagesScoreOneAndEachRetrievesItselfFirst) {
    const Trained& t = trained();
    ASSERT_GE(t.histograms.size(), 2000u);
    index::InvertedIndex ix;
    for (size_t i = 0; i < t.histograms.size(); ++i) ix.add(uint32_t(i), t.histograms[i]);
    int first = 0, checked = 0;
    for (size_t i = 0; i < t.histograms.size(); i += 7) {
        if (t.histograms[i].empty()) continue;
        ++checked;
        std::vector<index::Match> m = ix.query(t.histograms[i], 5);
        ASSERT_FALSE(m.empty());
        EXPECT_NEAR(ix.score(t.histograms[i], uint32_t(i)), 1.0, 1e-9);
        // Views of a symmetric shape can coincide exactly: then the tie goes to the lower id,
        // which must also score 1.
        if (m[0].image == i)
            ++first;
        else
            EXPECT_NEAR(m[0].score, 1.0, 1e-9) << "image " << i << " was beaten by " << m[0].image;
    }
    EXPECT_GT(checked, 250);
    EXPECT_GT(first, checked * 8 / 10);
}

TEST(InvertedIndex, RankingEqualsBruteForceExactly) {
    const Trained& t = trained();
    index::InvertedIndex ix;
    for (size_t i = 0; i < t.histograms.size(); ++i) ix.add(uint32_t(i * 3 + 1), t.histograms[i]);  // sparse ids
    for (size_t q = 0; q < t.histograms.size(); q += 101) {
        std::vector<index::Match> a = ix.query(t.histograms[q], 50), b = ix.brute_force(t.histograms[q], 50);
        ASSERT_EQ(a.size(), b.size());
        for (size_t k = 0; k < a.size(); ++k) {
            EXPECT_EQ(a[k].image, b[k].image);
            EXPECT_EQ(a[k].score, b[k].score);  // bit for bit
        }
        std::vector<uint32_t> cand = ix.candidates(t.histograms[q]);
        EXPECT_LE(cand.size(), ix.images());
        for (const index::Match& m : a) EXPECT_TRUE(std::binary_search(cand.begin(), cand.end(), m.image));
        // Every image's similarity at once: each one score()'s, bit for bit, 0 at the ids
        // never added, and positive exactly at the candidates.
        std::vector<double> all;
        ix.similarities(t.histograms[q], all);
        ASSERT_EQ(all.size(), (t.histograms.size() - 1) * 3 + 2);
        size_t positive = 0;
        for (uint32_t id = 0; id < all.size(); ++id) {
            if (id % 3 != 1) {
                EXPECT_EQ(all[id], 0.0) << "id " << id << " was never added";
                continue;
            }
            EXPECT_EQ(all[id], ix.score(t.histograms[q], id)) << "query " << q << " image " << id;
            positive += all[id] > 0.0;
        }
        EXPECT_EQ(positive, cand.size());
    }
    EXPECT_THROW(ix.add(1, t.histograms[0]), std::invalid_argument);
}

TEST(InvertedIndex, ShiftedOrScaledDrawingGivesANearIdenticalHistogram) {
    const Trained& t = trained();
    features::GalfExtractor galf(320);
    // One contour view drawn again shifted by 37 px and scaled by 0.8 on a larger canvas.
    const LineImage& original = corpus().images[400];
    LineImage canvas(480, 480);
    for (int y = 0; y < 320; ++y)
        for (int x = 0; x < 320; ++x)
            if (original.at(x, y)) canvas.at(int(37 + 0.8f * float(x)), int(21 + 0.8f * float(y))) = 255;
    LineImage again = features::skeletonize(features::normalize_image(canvas));
    auto words = index::assign_words(t.vocabulary, galf.extract(again).values);
    index::SparseHistogram h = index::tfidf_histogram(words, t.stats);
    double same = index::cosine_similarity(h, t.histograms[400]);
    EXPECT_GT(same, 0.8);
    // ... and much closer to its source than a typical other image is.
    double others = 0.0;
    for (size_t i = 0; i < t.histograms.size(); i += 50) others += index::cosine_similarity(h, t.histograms[i]);
    others /= double((t.histograms.size() + 49) / 50);
    EXPECT_GT(same, others + 0.3) << "mean similarity to others " << others;
}

}  // namespace
}  // namespace s2d

#include <fstream>

#include "engine/index/vocabulary_file.h"
#include "engine/io/atomic_file.h"

namespace s2d {
namespace {

TEST(VocabularyFile, RoundTripsAndRefusesDamage) {
    index::Vocabulary v;
    v.dims = 8;
    for (int i = 0; i < 8 * 12; ++i) v.centroids.push_back(float(i) * 0.25f - 3.0f);
    std::filesystem::path p = std::filesystem::temp_directory_path() / "s2d-vocab-test.s2dv";
    index::write_vocabulary(p, v);
    index::Vocabulary back = index::read_vocabulary(p);
    EXPECT_EQ(back.dims, 8);
    EXPECT_EQ(back.centroids, v.centroids);
    std::string bytes = io::read_file(p);
    auto expect_refused = [&](const std::string& damaged, const std::string& why) {
        std::filesystem::path q = std::filesystem::temp_directory_path() / "s2d-vocab-damaged.s2dv";
        std::ofstream(q, std::ios::binary) << damaged;
        try {
            index::read_vocabulary(q);
            ADD_FAILURE() << "accepted: " << why;
        } catch (const io::FileError& e) {
            EXPECT_NE(std::string(e.what()).find(why), std::string::npos) << e.what();
        }
    };
    std::string flipped = bytes;
    flipped[40] ^= 0x10;
    expect_refused(flipped, "checksum mismatch");
    expect_refused(bytes.substr(0, bytes.size() - 5), "truncated");
    std::string newer = bytes;
    newer[4] = 9;
    expect_refused(newer, "newer than this s2d reads");
    expect_refused("hello", "not an s2d vocabulary file");
}

TEST(AtomicFile, AFailedWriteLeavesTheOldFileIntact) {
    std::filesystem::path dir = std::filesystem::temp_directory_path() / "s2d-atomic-test";
    std::filesystem::create_directories(dir);
    std::filesystem::path p = dir / "f.bin";
    io::write_file_atomically(p, std::string("old contents"));
    // Writing into a folder that does not exist fails before anything is replaced.
    EXPECT_THROW(io::write_file_atomically(dir / "missing" / "f.bin", std::string("x")), io::FileError);
    EXPECT_EQ(io::read_file(p), "old contents");
    io::write_file_atomically(p, std::string("new"));
    EXPECT_EQ(io::read_file(p), "new");
    for (const auto& e : std::filesystem::directory_iterator(dir))
        EXPECT_EQ(e.path().filename(), "f.bin") << "temporary file left";
}

}  // namespace
}  // namespace s2d

#include "engine/index/term_index.h"

namespace s2d {
namespace {

TEST(TermIndex, CandidateIntersection) {
    EXPECT_EQ(index::intersect_sorted({{1, 3, 5, 9}, {0, 3, 5, 7, 9}, {3, 9, 11}}), (std::vector<uint32_t>{3, 9}));
    EXPECT_TRUE(index::intersect_sorted({}).empty());
    EXPECT_TRUE(index::intersect_sorted({{1, 2}, {}}).empty());
}

TEST(TermIndex, HistogramUsesTheTermsOwnVocabularyAndStatistics) {
    const Trained& t = trained();
    index::TermIndex term;
    term.vocabulary = t.vocabulary;
    term.statistics = t.stats;
    const features::GalfFeatures& f = corpus().features[123];
    index::SparseHistogram h = term.histogram(f.values);
    EXPECT_NEAR(index::cosine_similarity(h, t.histograms[123]), 1.0, 1e-9);
    EXPECT_TRUE(term.histogram({}).empty());
}

// A query that is not an indexed image: three quarters of an image's features (a drawing with
// lines missing). The inverted index ranks exactly as a scan of every image's cosine does
// (scores within 1e-12, ties by id), and the image the features came from is in the top 5 for
// most queries.
TEST(InvertedIndex, APartialDrawingRanksAsAScanAndFindsItsImage) {
    const Trained& t = trained();
    index::TermIndex term;
    term.vocabulary = t.vocabulary;
    term.statistics = t.stats;
    index::InvertedIndex ix;
    for (size_t i = 0; i < t.histograms.size(); ++i) ix.add(uint32_t(i), t.histograms[i]);
    const int dims = int(t.vocabulary.dims);
    int found = 0, checked = 0;
    for (size_t i = 0; i < corpus().features.size(); i += 23) {
        const std::vector<float>& all = corpus().features[i].values;
        std::vector<float> partial;
        for (size_t k = 0; k * size_t(dims) < all.size(); ++k)
            if (k % 4 != 3)
                partial.insert(partial.end(), all.begin() + long(k * dims), all.begin() + long((k + 1) * dims));
        const index::SparseHistogram h = term.histogram(partial);
        if (h.empty() || (h.words == t.histograms[i].words && h.weights == t.histograms[i].weights))
            continue;  // too few features to leave any out
        ++checked;
        std::vector<std::pair<double, uint32_t>> scan;
        for (size_t j = 0; j < t.histograms.size(); ++j)
            scan.push_back({-index::cosine_similarity(h, t.histograms[j]), uint32_t(j)});
        std::sort(scan.begin(), scan.end());
        const std::vector<index::Match> m = ix.query(h, 5);
        ASSERT_EQ(m.size(), 5u);
        for (size_t r = 0; r < m.size(); ++r) {
            EXPECT_NEAR(m[r].score, -scan[r].first, 1e-12) << "query " << i << ", rank " << r;
            // Where no tie with the next one leaves the order to the ids, the same image.
            if (r + 1 < m.size() && std::abs(scan[r].first - scan[r + 1].first) > 1e-12) {
                EXPECT_EQ(m[r].image, scan[r].second) << "query " << i << ", rank " << r;
            }
        }
        found += std::any_of(m.begin(), m.end(), [&](const index::Match& x) { return x.image == i; });
    }
    EXPECT_GT(checked, 60);
    EXPECT_GT(found, checked * 7 / 10) << found << " of " << checked
                                       << " partial drawings found their image in the top 5";
}

}  // namespace
}  // namespace s2d
