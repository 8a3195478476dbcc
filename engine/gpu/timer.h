#pragma once
// GPU time between points in a command buffer, from timestamp queries.
#include <vector>
#include <vulkan/vulkan.h>

#include "engine/gpu/context.h"

namespace s2d::gpu {

class GpuTimer {
public:
    GpuTimer(Context& context, uint32_t max_stamps);
    // Resets the pool; record before the first stamp in each submission.
    void reset(VkCommandBuffer commands);
    // Records timestamp `index` once all earlier work has passed `stage`.
    void stamp(VkCommandBuffer commands, uint32_t index, VkPipelineStageFlags2 stage);
    // Milliseconds from stamp 0 to every stamp 1..count-1 (call after the submission finished).
    std::vector<double> read_ms(uint32_t count) const;

private:
    Context* context_;
    UniqueQueryPool pool_;
    uint32_t max_stamps_;
};

}  // namespace s2d::gpu
