#include "engine/gpu/timer.h"

#include "engine/gpu/check.h"

namespace s2d::gpu {

GpuTimer::GpuTimer(Context& context, uint32_t max_stamps) : context_(&context), max_stamps_(max_stamps) {
    VkQueryPoolCreateInfo info{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    info.queryType = VK_QUERY_TYPE_TIMESTAMP;
    info.queryCount = max_stamps;
    VkQueryPool pool;
    S2D_VK_CHECK(vkCreateQueryPool(context.device(), &info, nullptr, &pool));
    pool_ = UniqueQueryPool(context.device(), pool);
}

void GpuTimer::reset(VkCommandBuffer commands) { vkCmdResetQueryPool(commands, pool_.get(), 0, max_stamps_); }

void GpuTimer::stamp(VkCommandBuffer commands, uint32_t index, VkPipelineStageFlags2 stage) {
    vkCmdWriteTimestamp2(commands, stage, pool_.get(), index);
}

std::vector<double> GpuTimer::read_ms(uint32_t count) const {
    std::vector<uint64_t> ticks(count);
    S2D_VK_CHECK(vkGetQueryPoolResults(context_->device(), pool_.get(), 0, count, count * sizeof(uint64_t),
                                       ticks.data(), sizeof(uint64_t),
                                       VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT));
    std::vector<double> ms(count, 0.0);
    for (uint32_t i = 1; i < count; ++i) ms[i] = double(ticks[i] - ticks[0]) * context_->timestamp_period_ns() * 1e-6;
    return ms;
}

}  // namespace s2d::gpu
