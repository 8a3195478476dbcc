#pragma once
// The fused feature pass: normalised drawings -> thinning -> GALF -> words with every
// intermediate on the device. The host uploads the bit-packed drawings once and reads back
// only the words (and, between thinning submissions, one "still changing" flag per drawing);
// GALF's transforms, its descriptors (kept keypoints packed without gaps on the device) and
// the word assignment run in one submission. Each stage is the same kernel its stand-alone
// class runs (SkeletonGpu, GalfGpu, WordAssignerGpu), so the pass adds only the glue kernels:
// which patches hold a line, their packing, the transform's input and the descriptors.
//
// Its words equal the CPU path's but for features within float rounding of a tie between two
// words: thinning is bit-identical, responses agree within 1e-4 of their peak, and the
// descriptors are computed from them in the CPU's double arithmetic (tests/features_test.cpp).
// It needs shaderFloat64.
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include "engine/features/galf.h"
#include "engine/features/line_image.h"
#include "engine/gpu/context.h"

namespace s2d::index {
class WordAssignerGpu;
}

namespace s2d::features {

class GalfGpu;
class SkeletonGpu;

struct FeaturePassResult {
    std::vector<std::vector<uint16_t>> words;  // per drawing, one per kept keypoint
    // Only when asked for: the descriptors as GalfExtractor::extract() gives them.
    std::vector<GalfFeatures> features;
};

// Where a run's time went (summed over its chunks): thinning on the host's clock, the rest
// from timestamps in the fused submission.
struct FeaturePassTimes {
    double thin_ms = 0, select_ms = 0, load_ms = 0, transform_ms = 0, tables_ms = 0, describe_ms = 0, assign_ms = 0;
    std::string summary() const;  // "thin 8 ms, select 1 ms, ..."
};

class FeaturePassGpu {
public:
    // The stages it runs; they must outlive the pass.
    FeaturePassGpu(gpu::Context& context, SkeletonGpu& thin, GalfGpu& gabor);
    ~FeaturePassGpu();
    FeaturePassGpu(const FeaturePassGpu&) = delete;
    FeaturePassGpu& operator=(const FeaturePassGpu&) = delete;

    // Words of normalised drawings (all of GalfGpu's image size) in `assign`'s vocabulary.
    FeaturePassResult run(const std::vector<LineImage>& drawings, const index::WordAssignerGpu& assign,
                          bool with_features = false);

    // The most drawings one run of the pass takes (the rest go in further runs).
    size_t drawings_per_run() const { return per_run_; }
    const FeaturePassTimes& last_times() const { return times_; }

private:
    struct Kernels;
    void run_chunk(const LineImage* drawings, size_t count, const index::WordAssignerGpu& assign, bool with_features,
                   FeaturePassResult& out);

    gpu::Context& context_;
    SkeletonGpu& thin_;
    GalfGpu& gabor_;
    size_t per_run_ = 0;
    FeaturePassTimes times_;
    std::unique_ptr<Kernels> kernels_;
};

}  // namespace s2d::features
