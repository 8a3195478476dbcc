#pragma once
// Which device runs each feature stage (gpu/backend.h has the choice every stage takes): for
// "auto" the engine measures both paths of each stage on the device at hand (a short
// calibration on real line images) and picks the faster. The measurement, not the device
// type, decides; docs/performance.md has what it finds on lavapipe.
#include <string>
#include <vector>

#include "engine/features/line_image.h"
#include "engine/gpu/backend.h"
#include "engine/index/vocabulary.h"

namespace s2d::features {

struct StageChoice {
    bool on_gpu = false;
    double cpu_ms_per_image = 0.0;  // measured (0 when not measured)
    double gpu_ms_per_image = 0.0;
};

struct FeatureBackendChoice {
    StageChoice thin, gabor, assign;
    std::string summary() const;  // one line, e.g. "thin cpu (0.2 vs 13.1 ms/image), ..."
};

// Vulkan or Cpu: every stage there, nothing measured. Automatic: times each stage both ways
// on `sample` (normalised images; a dozen is plenty), after a warm-up, and keeps the faster.
// Without a context everything runs on the CPU.
// An empty vocabulary leaves the assignment stage on the CPU, unmeasured.
FeatureBackendChoice choose_feature_backends(gpu::Backend requested, gpu::Context* context,
                                             const std::vector<LineImage>& sample, const index::Vocabulary& vocabulary);

// The assignment stage alone, on `features` (the descriptors of `images` drawings): for a
// database build, which trains its vocabularies after the other stages have run.
StageChoice choose_assign_backend(gpu::Backend requested, gpu::Context* context, const std::vector<float>& features,
                                  size_t images, const index::Vocabulary& vocabulary);

}  // namespace s2d::features
