// The realism measure: Chamfer distance, the quarter-turn search, MMD and coverage, on models
// whose answers are known (a collection holding a real model's exact copy, turned; one that
// holds nothing of a class).
#include <cmath>

#include <gtest/gtest.h>

#include "database/default_database.h"
#include "database/generator.h"
#include "engine/evaluation/realism.h"

namespace s2d {
namespace {

using database::ObjectClass;

TEST(Realism, ChamferIsZeroForACopySymmetricAndItsValueForAShift) {
    std::vector<glm::vec3> a, b;
    for (int i = 0; i < 100; ++i) a.push_back({float(i), 0.0f, 0.0f});
    EXPECT_EQ(evaluation::chamfer_distance(a, a), 0.0);
    for (glm::vec3 p : a) b.push_back(p + glm::vec3(0.0f, 0.1f, 0.0f));
    // Every point's nearest is its shifted twin, 0.1 away, both ways: 0.01 + 0.01.
    EXPECT_NEAR(evaluation::chamfer_distance(a, b), 0.02, 1e-6);
    EXPECT_EQ(evaluation::chamfer_distance(a, b), evaluation::chamfer_distance(b, a));
}

evaluation::RealismShape shape_of(ObjectClass c, int index, uint64_t seed) {
    return evaluation::realism_shape(database::analyse_generated(database::generate_model(c, index, {}), {}), 1024,
                                     seed);
}

TEST(Realism, ACopyTurnedAQuarterIsFoundAndMeasuresNearZero) {
    std::vector<evaluation::RealismShape> real = {
        shape_of(ObjectClass::Chair, 0, 1), shape_of(ObjectClass::Chair, 1, 2), shape_of(ObjectClass::Chair, 2, 3)};
    // Candidates: chair 1 sampled afresh and turned a quarter about +y, and a table.
    evaluation::RealismShape turned = shape_of(ObjectClass::Chair, 1, 99);
    for (glm::vec3& p : turned.points) p = {-p.z, p.y, p.x};
    std::vector<evaluation::RealismShape> candidates = {turned, shape_of(ObjectClass::Table, 0, 4)};
    evaluation::RealismResult r = evaluation::measure_realism(real, candidates);
    ASSERT_EQ(r.matches.size(), 3u);
    const evaluation::RealismMatch& m = r.matches[1];
    EXPECT_EQ(m.real, 1u);
    EXPECT_EQ(m.nearest_candidate, 0u);
    // The candidate (x, z) -> (-z, x) is met by turning the real model's samples three quarter
    // turns of (x, z) -> (z, -x): matched with one quarter turn of the candidate.
    EXPECT_EQ(m.quarter_turns, 1);
    // Two samplings of one surface: what is left is the samples' spacing, far under the
    // distance to another chair.
    EXPECT_LT(m.to_candidate, 0.25 * m.to_real);
    ASSERT_EQ(r.classes.size(), 1u);  // the table has no real class mate
    const evaluation::RealismClass& c = r.classes[0];
    EXPECT_EQ(c.object_class, ObjectClass::Chair);
    EXPECT_EQ(c.real, 3u);
    EXPECT_EQ(c.candidates, 1u);
    // One candidate covers one real model of three.
    EXPECT_NEAR(c.cov_candidates, 1.0 / 3.0, 1e-12);
    double mmd = 0.0;
    for (const auto& x : r.matches) mmd += x.to_candidate / 3.0;
    EXPECT_NEAR(c.mmd_candidates, mmd, 1e-12);
    EXPECT_GT(c.mmd_real, 0.0);
}

}  // namespace
}  // namespace s2d
