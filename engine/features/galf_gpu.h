#pragma once
// The Gabor filtering of GALF (galf.h) on the GPU: a batch of images is transformed with
// VkFFT, multiplied by every orientation's filter, transformed back and turned into response
// magnitudes, all in one submission; the response maps are read back and the descriptors
// assembled by GalfExtractor::describe(), the same code the CPU path uses. VkFFT compiles its
// kernels with glslang when the extractor is created.
#include <memory>
#include <vector>

#include "engine/features/galf.h"
#include "engine/gpu/buffer.h"
#include "engine/gpu/context.h"

namespace s2d::features {

class GalfGpu {
public:
    // `batch`: images per submission (buffers are sized for it).
    GalfGpu(gpu::Context& context, int image_size, const GalfParams& params = {}, int batch = 16);
    ~GalfGpu();

    // Response maps of each image: result[i][o] has response_size()^2 floats, like
    // GalfExtractor::responses().
    std::vector<std::vector<std::vector<float>>> responses(const std::vector<LineImage>& images);
    // Descriptors of each image.
    std::vector<GalfFeatures> extract(const std::vector<LineImage>& images);

    const GalfExtractor& cpu() const { return cpu_; }
    double last_gpu_ms() const;

    // For passes that keep their data on the device (feature_pass_gpu.h): images per transform,
    // the buffer a transform reads (batch() images of n^2 complex values, row-major; slots past
    // the live images must be zero), and the one it writes (batch() by orientations response
    // maps of response_size()^2 floats; it is also a uniform texel buffer).
    uint32_t batch() const;
    const gpu::Buffer& spectrum() const;
    const gpu::Buffer& response_maps() const;
    // Records forward transform, filters, inverse transforms and magnitudes. The spectrum must
    // be written and made visible to compute shaders before; the caller puts a barrier after.
    void record_transform(VkCommandBuffer cmd) const;

private:
    struct State;
    GalfExtractor cpu_;  // filters and describe()
    std::unique_ptr<State> state_;
};

}  // namespace s2d::features
