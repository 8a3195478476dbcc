#pragma once
// The clicks experiment (rebuild.h) repeated at several noise levels of the sketch model: how
// the excess clicks with and without context grow as sketches get rougher, and where context's
// paired difference is told from noise. A table and a plot (a panel per class, a line per
// lambda setting; a star where the 95% interval of the difference excludes zero).
#include <string>
#include <vector>

#include "engine/evaluation/rebuild.h"

namespace s2d::evaluation {

struct NoiseSweep {
    std::vector<float> levels;
    std::vector<RebuildResult> results;  // one per level
};

NoiseSweep sweep_noise(const retrieval::RetrievalIndex& index, const RebuildParams& params,
                       const std::vector<float>& levels);

// | class | noise | excess, first lambdas | excess, last lambdas | difference (95% CI) |
std::string noise_sweep_markdown(const NoiseSweep& sweep, const RebuildParams& params);
void write_noise_sweep_plot(const std::string& path, const NoiseSweep& sweep, const RebuildParams& params);

}  // namespace s2d::evaluation
