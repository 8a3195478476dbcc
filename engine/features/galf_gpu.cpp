#include "engine/features/galf_gpu.h"

#include <cstring>
#include <mutex>
#include <stdexcept>

#include "engine/features/vkfft_glue.h"

#include "engine/gpu/buffer.h"
#include "engine/gpu/check.h"
#include "engine/gpu/image.h"
#include "engine/gpu/pipeline.h"
#include "engine/gpu/timer.h"
#include "shaders/shared/galf_push.h"

namespace s2d::features {

static_assert(sizeof(gpu_layout::GalfPush) == 64);

namespace {

// glslang, which VkFFT compiles with, is set up once per process and never torn down
// (its global state outlives any one extractor).
void initialise_glslang_once() {
    static std::once_flag once;
    std::call_once(once, [] { s2d_fft_initialise_compiler(); });
}

void check_vkfft(int r, const char* what) {
    if (r != 0) throw std::runtime_error(std::string("VkFFT ") + what + " failed with code " + std::to_string(r));
}

}  // namespace

struct GalfGpu::State {
    gpu::Context& context;
    int batch;
    uint32_t n, n2, m, m2;
    uint32_t orientations;
    gpu::Buffer staging, spectrum, filtered, filters, responses, readback;
    gpu::Pipeline filter_pipeline, magnitude_pipeline;
    gpu::GpuTimer timer;
    VkFence fence = VK_NULL_HANDLE;
    VkCommandPool pool = VK_NULL_HANDLE;
    VkDevice device;
    VkPhysicalDevice physical;
    VkQueue queue;
    VkBuffer spectrum_handle = VK_NULL_HANDLE, filtered_handle = VK_NULL_HANDLE;
    uint64_t spectrum_size = 0, filtered_size = 0;
    S2dFft* forward = nullptr;
    S2dFft* inverse = nullptr;
    double gpu_ms = 0.0;

    State(gpu::Context& c, int b, uint32_t size, uint32_t response, uint32_t o)
        : context(c),
          batch(b),
          n(size),
          n2(size * size),
          m(response),
          m2(response * response),
          orientations(o),
          timer(c, 4) {}
    ~State() {
        s2d_fft_destroy(forward);
        s2d_fft_destroy(inverse);
        if (fence) vkDestroyFence(context.device(), fence, nullptr);
        if (pool) vkDestroyCommandPool(context.device(), pool, nullptr);
    }
};

GalfGpu::GalfGpu(gpu::Context& context, int image_size, const GalfParams& params, int batch)
    : cpu_(image_size, params) {
    if (batch < 1) throw std::invalid_argument("GALF batch must be positive");
    const uint32_t n = uint32_t(image_size);
    const uint32_t m = uint32_t(cpu_.response_size());
    state_ = std::make_unique<State>(context, batch, n, m, uint32_t(params.orientations));
    State& s = *state_;
    s.device = context.device();
    s.physical = context.physical_device();
    s.queue = context.queue();
    const VkDeviceSize complex_bytes = VkDeviceSize(s.n2) * 8;
    s.spectrum_size = complex_bytes * uint32_t(batch);
    s.filtered_size = VkDeviceSize(s.m2) * 8 * uint32_t(batch) * s.orientations;
    s.staging = gpu::Buffer(context, s.spectrum_size, 0, gpu::MemoryKind::Upload);
    s.spectrum = gpu::Buffer(context, s.spectrum_size, 0, gpu::MemoryKind::DeviceLocal);
    s.filtered = gpu::Buffer(context, s.filtered_size, 0, gpu::MemoryKind::DeviceLocal);
    s.filters = gpu::Buffer(context, VkDeviceSize(s.m2) * 4 * s.orientations, 0, gpu::MemoryKind::Upload);
    s.responses = gpu::Buffer(context, VkDeviceSize(s.m2) * 4 * s.orientations * uint32_t(batch),
                              VK_BUFFER_USAGE_UNIFORM_TEXEL_BUFFER_BIT, gpu::MemoryKind::DeviceLocal);
    s.readback = gpu::Buffer(context, s.responses.size(), 0, gpu::MemoryKind::Readback);
    auto* f = static_cast<float*>(s.filters.mapped());
    for (uint32_t o = 0; o < s.orientations; ++o)
        std::memcpy(f + size_t(o) * s.m2, cpu_.filter(int(o)).data(), s.m2 * 4);
    s.filter_pipeline = gpu::create_compute_pipeline(context, "galf_filter.comp", sizeof(gpu_layout::GalfPush));
    s.magnitude_pipeline = gpu::create_compute_pipeline(context, "galf_magnitude.comp", sizeof(gpu_layout::GalfPush));

    // VkFFT submits its own set-up work (look-up tables), with its own pool and fence.
    VkFenceCreateInfo fence_info{VK_STRUCTURE_TYPE_FENCE_CREATE_INFO};
    S2D_VK_CHECK(vkCreateFence(s.device, &fence_info, nullptr, &s.fence));
    VkCommandPoolCreateInfo pool_info{VK_STRUCTURE_TYPE_COMMAND_POOL_CREATE_INFO};
    pool_info.flags = VK_COMMAND_POOL_CREATE_RESET_COMMAND_BUFFER_BIT;
    pool_info.queueFamilyIndex = context.queue_family();
    S2D_VK_CHECK(vkCreateCommandPool(s.device, &pool_info, nullptr, &s.pool));

    initialise_glslang_once();
    s.spectrum_handle = s.spectrum.handle();
    s.filtered_handle = s.filtered.handle();
    check_vkfft(s2d_fft_create(&s.forward, &s.physical, &s.device, &s.queue, &s.pool, &s.fence, &s.spectrum_handle,
                               &s.spectrum_size, n, uint32_t(batch)),
                "forward plan");
    check_vkfft(s2d_fft_create(&s.inverse, &s.physical, &s.device, &s.queue, &s.pool, &s.fence, &s.filtered_handle,
                               &s.filtered_size, m, uint32_t(batch) * s.orientations),
                "inverse plan");
}

GalfGpu::~GalfGpu() = default;

double GalfGpu::last_gpu_ms() const { return state_->gpu_ms; }

uint32_t GalfGpu::batch() const { return uint32_t(state_->batch); }
const gpu::Buffer& GalfGpu::spectrum() const { return state_->spectrum; }
const gpu::Buffer& GalfGpu::response_maps() const { return state_->responses; }

void GalfGpu::record_transform(VkCommandBuffer cmd) const {
    State& s = *state_;
    gpu_layout::GalfPush push{s.spectrum.address(),
                              s.filtered.address(),
                              s.filters.address(),
                              s.responses.address(),
                              s.n,
                              s.m,
                              s.orientations,
                              uint32_t(s.batch),
                              1.0f / float(s.n2),
                              0,
                              0,
                              0};
    check_vkfft(s2d_fft_append(s.forward, &cmd, 0), "forward transform");
    gpu::compute_to_compute_barrier(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.filter_pipeline.pipeline.get());
    vkCmdPushConstants(cmd, s.filter_pipeline.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, (s.m2 + 255) / 256, s.orientations, uint32_t(s.batch));
    gpu::compute_to_compute_barrier(cmd);
    check_vkfft(s2d_fft_append(s.inverse, &cmd, 1), "inverse transform");
    gpu::compute_to_compute_barrier(cmd);
    vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_COMPUTE, s.magnitude_pipeline.pipeline.get());
    vkCmdPushConstants(cmd, s.magnitude_pipeline.layout.get(), VK_SHADER_STAGE_ALL, 0, sizeof(push), &push);
    vkCmdDispatch(cmd, (s.m2 * s.orientations * uint32_t(s.batch) + 255) / 256, 1, 1);
}

std::vector<std::vector<std::vector<float>>> GalfGpu::responses(const std::vector<LineImage>& images) {
    State& s = *state_;
    const int n = cpu_.image_size();
    std::vector<std::vector<std::vector<float>>> out;
    s.gpu_ms = 0.0;
    for (size_t start = 0; start < images.size(); start += size_t(s.batch)) {
        const uint32_t count = uint32_t(std::min(images.size() - start, size_t(s.batch)));
        auto* up = static_cast<float*>(s.staging.mapped());
        std::memset(up, 0, s.spectrum_size);
        for (uint32_t i = 0; i < count; ++i) {
            const LineImage& im = images[start + i];
            if (im.width != n || im.height != n)
                throw std::invalid_argument("GALF expects " + std::to_string(n) + "x" + std::to_string(n) + " images");
            float* dst = up + size_t(i) * s.n2 * 2;
            for (uint32_t p = 0; p < s.n2; ++p) dst[2 * p] = im.pixels[p] ? 1.0f : 0.0f;
        }
        s.context.submit_and_wait([&](VkCommandBuffer cmd) {
            s.timer.reset(cmd);
            VkBufferCopy region{0, 0, s.spectrum_size};
            vkCmdCopyBuffer(cmd, s.staging.handle(), s.spectrum.handle(), 1, &region);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT,
                                VK_ACCESS_2_SHADER_STORAGE_READ_BIT | VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT);
            s.timer.stamp(cmd, 0, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
            record_transform(cmd);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT, VK_ACCESS_2_SHADER_STORAGE_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_READ_BIT);
            s.timer.stamp(cmd, 1, VK_PIPELINE_STAGE_2_COMPUTE_SHADER_BIT);
            VkBufferCopy back{0, 0, VkDeviceSize(s.m2) * 4 * s.orientations * count};
            vkCmdCopyBuffer(cmd, s.responses.handle(), s.readback.handle(), 1, &back);
            gpu::memory_barrier(cmd, VK_PIPELINE_STAGE_2_COPY_BIT, VK_ACCESS_2_TRANSFER_WRITE_BIT,
                                VK_PIPELINE_STAGE_2_HOST_BIT, VK_ACCESS_2_HOST_READ_BIT);
        });
        s.gpu_ms += s.timer.read_ms(2)[1];
        s.readback.invalidate();
        const auto* r = static_cast<const float*>(s.readback.mapped());
        for (uint32_t i = 0; i < count; ++i) {
            std::vector<std::vector<float>> maps;
            for (uint32_t o = 0; o < s.orientations; ++o) {
                const float* src = r + (size_t(i) * s.orientations + o) * s.m2;
                maps.emplace_back(src, src + s.m2);
            }
            out.push_back(std::move(maps));
        }
    }
    return out;
}

std::vector<GalfFeatures> GalfGpu::extract(const std::vector<LineImage>& images) {
    std::vector<std::vector<std::vector<float>>> maps = responses(images);
    std::vector<GalfFeatures> out(images.size());
#pragma omp parallel for schedule(dynamic)
    for (int i = 0; i < int(images.size()); ++i) out[size_t(i)] = cpu_.describe(images[size_t(i)], maps[size_t(i)]);
    return out;
}

}  // namespace s2d::features
