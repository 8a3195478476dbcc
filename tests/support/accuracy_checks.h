#pragma once
// Checks of the retrieval-accuracy experiment that a wrong count fails: a rate is a count of
// accurate scenarios over the scenarios; asking for no consistent part in the top 10 makes
// every scenario accurate, asking for more than 10 makes none; asking for more never raises a
// rate.
#include <gtest/gtest.h>

#include <cmath>

#include "engine/evaluation/accuracy.h"

namespace s2d::testing {

inline void expect_accuracy_counts_scenarios(const retrieval::RetrievalIndex& index, evaluation::AccuracyParams p) {
    std::map<int, evaluation::AccuracyResult> by_needed;
    for (int needed : {0, 1, 3, p.top + 1}) {
        p.needed = needed;
        by_needed[needed] = evaluation::evaluate_accuracy(index, p);
    }
    const evaluation::AccuracyResult& all = by_needed[0];
    ASSERT_FALSE(all.rate.empty());
    for (const auto& [group, rates] : all.rate) {
        const int scenarios = all.scenarios.at(group);
        ASSERT_GT(scenarios, 0) << database::class_group_name(group);
        for (const auto& [l, rate] : rates) {
            SCOPED_TRACE(std::string(database::class_group_name(group)) + " lambda " + std::to_string(l.first) + "," +
                         std::to_string(l.second));
            EXPECT_EQ(rate, 1.0);
            EXPECT_EQ(by_needed[p.top + 1].rate.at(group).at(l), 0.0);
            double earlier = 1.0;
            for (int needed : {1, 3}) {
                const double r = by_needed[needed].rate.at(group).at(l);
                EXPECT_EQ(by_needed[needed].scenarios.at(group), scenarios);  // the same scenarios whatever is asked
                EXPECT_NEAR(r * scenarios, std::round(r * scenarios), 1e-9) << "a rate is a count over the scenarios";
                EXPECT_LE(r, earlier);
                earlier = r;
            }
        }
    }
}

}  // namespace s2d::testing
