// The database build with its feature stages on the Vulkan device against the CPU build, on
// the generated collection (one model of each class): the same words.
#include <gtest/gtest.h>

#include "database/default_database.h"
#include "database/view_build.h"
#include "tests/support/gpu_test.h"
#include "tests/support/small_views.h"

namespace s2d {
namespace {

class ViewBuildGpu : public testing::GpuTest {};

struct Agreement {
    size_t words = 0, differ = 0;
};

Agreement compare(const database::ViewData& a, const database::ViewData& b) {
    Agreement r;
    for (size_t m = 0; m < a.words.size(); ++m)
        for (size_t p = 0; p < a.words[m].size(); ++p) {
            const database::PartWords &x = a.words[m][p], &y = b.words[m][p];
            auto add = [&](const database::Words& u, const database::Words& v) {
                EXPECT_EQ(u.size(), v.size());  // the keypoints kept do not depend on the device
                for (size_t i = 0; i < std::min(u.size(), v.size()); ++i) r.differ += u[i] != v[i];
                r.words += u.size();
            };
            for (size_t v = 0; v < x.sketch.size(); ++v) add(x.sketch[v], y.sketch[v]);
            for (size_t o = 0; o < 2; ++o) {
                add(x.style[o], y.style[o]);
                add(x.detail[o], y.detail[o]);
            }
        }
    return r;
}

TEST_F(ViewBuildGpu, EveryStageOnVulkanGivesTheCpuBuildsWords) {
    database::GeneratorParams g;
    g.count = 6;
    database::Database db = database::build_default_database(g);
    database::ViewBuildParams p = testing::small_view_params(6, 128, 24, 20000, 5);
    database::ViewBuildReport cpu_report, gpu_report;
    database::ViewData cpu = database::build_view_data(db.models, p, {}, {}, &cpu_report);
    database::ViewData gpu =
        database::build_view_data(db.models, p, {}, {}, &gpu_report, {gpu::Backend::Vulkan, &context()});
    EXPECT_EQ(gpu_report.backends, "thin vulkan, gabor vulkan, assign vulkan");
    EXPECT_EQ(cpu_report.backends, "thin cpu, gabor cpu, assign cpu");
    Agreement a = compare(cpu, gpu);
    std::printf("%zu words, %zu differ between the CPU and the Vulkan build\n", a.words, a.differ);
    EXPECT_GT(a.words, 5000u);
    // Thinning is bit-identical and assignment does the CPU's arithmetic; the Gabor responses
    // agree within 1e-4, which can move a descriptor across a near-tie between two words (and,
    // through the vocabulary samples, a centroid by as much).
    EXPECT_LE(a.differ, a.words / 1000);
}

TEST_F(ViewBuildGpu, AutomaticChoosesPerStageAndKeepsTheWords) {
    database::GeneratorParams g;
    g.count = 6;
    database::Database db = database::build_default_database(g);
    database::ViewBuildParams p = testing::small_view_params(4, 128, 24, 20000, 5);
    database::ViewBuildReport report;
    database::ViewData cpu = database::build_view_data(db.models, p);
    database::ViewData chosen =
        database::build_view_data(db.models, p, {}, {}, &report, {gpu::Backend::Automatic, &context()});
    // Every stage was measured both ways.
    EXPECT_NE(report.backends.find("thin"), std::string::npos);
    EXPECT_NE(report.backends.find("ms/image"), std::string::npos) << report.backends;
    Agreement a = compare(cpu, chosen);
    EXPECT_LE(a.differ, a.words / 1000) << report.backends;
}

}  // namespace
}  // namespace s2d
