#include "engine/features/feature_backend.h"

#include <chrono>
#include <cstdio>
#include <stdexcept>

#include "engine/features/galf.h"
#include "engine/features/galf_gpu.h"
#include "engine/features/skeleton.h"
#include "engine/features/skeleton_gpu.h"
#include "engine/index/assign_gpu.h"

namespace s2d::features {
namespace {

template <typename F>
double ms_per_image(F&& f, size_t images) {
    f();  // warm-up: pipelines compile (and VkFFT plans build) on first use
    auto t0 = std::chrono::steady_clock::now();
    f();
    double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return ms / double(std::max<size_t>(images, 1));
}

void decide(StageChoice& s) { s.on_gpu = s.gpu_ms_per_image < s.cpu_ms_per_image; }

}  // namespace

std::string FeatureBackendChoice::summary() const {
    auto one = [](const char* name, const StageChoice& s) {
        char buf[128];
        if (s.cpu_ms_per_image > 0.0 || s.gpu_ms_per_image > 0.0)
            std::snprintf(buf, sizeof buf, "%s %s (cpu %.2f, vulkan %.2f ms/image)", name, s.on_gpu ? "vulkan" : "cpu",
                          s.cpu_ms_per_image, s.gpu_ms_per_image);
        else
            std::snprintf(buf, sizeof buf, "%s %s", name, s.on_gpu ? "vulkan" : "cpu");
        return std::string(buf);
    };
    return one("thin", thin) + ", " + one("gabor", gabor) + ", " + one("assign", assign);
}

FeatureBackendChoice choose_feature_backends(gpu::Backend requested, gpu::Context* context,
                                             const std::vector<LineImage>& sample,
                                             const index::Vocabulary& vocabulary) {
    FeatureBackendChoice c;
    if (!context || requested == gpu::Backend::Cpu) return c;
    if (requested == gpu::Backend::Vulkan) {
        c.thin.on_gpu = c.gabor.on_gpu = c.assign.on_gpu = true;
        return c;
    }
    if (sample.empty()) throw std::invalid_argument("backend calibration needs sample images");
    const int size = sample[0].width;

    std::vector<LineImage> skeletons;
    c.thin.cpu_ms_per_image = ms_per_image(
        [&] {
            skeletons.clear();
            for (const LineImage& im : sample) skeletons.push_back(skeletonize(im));
        },
        sample.size());
    SkeletonGpu thin_gpu(*context);
    c.thin.gpu_ms_per_image = ms_per_image([&] { thin_gpu.skeletonize(sample); }, sample.size());
    decide(c.thin);

    GalfExtractor galf(size);
    std::vector<float> values;
    c.gabor.cpu_ms_per_image = ms_per_image(
        [&] {
            values.clear();
            for (const LineImage& s : skeletons) {
                GalfFeatures f = galf.extract(s);
                values.insert(values.end(), f.values.begin(), f.values.end());
            }
        },
        skeletons.size());
    GalfGpu galf_gpu(*context, size, {}, int(std::min<size_t>(skeletons.size(), 16)));
    c.gabor.gpu_ms_per_image = ms_per_image([&] { galf_gpu.extract(skeletons); }, skeletons.size());
    decide(c.gabor);

    c.assign = choose_assign_backend(requested, context, values, skeletons.size(), vocabulary);
    return c;
}

StageChoice choose_assign_backend(gpu::Backend requested, gpu::Context* context, const std::vector<float>& features,
                                  size_t images, const index::Vocabulary& vocabulary) {
    StageChoice s;
    if (!context || requested == gpu::Backend::Cpu) return s;
    if (requested == gpu::Backend::Vulkan) {
        s.on_gpu = true;
        return s;
    }
    if (features.empty() || vocabulary.size() == 0) return s;
    s.cpu_ms_per_image = ms_per_image([&] { index::assign_words(vocabulary, features); }, images);
    index::WordAssignerGpu assign_gpu(*context, vocabulary);
    s.gpu_ms_per_image = ms_per_image([&] { assign_gpu.assign(features); }, images);
    decide(s);
    return s;
}

}  // namespace s2d::features
