#include "vk/timer.h"

#include "vk/check.h"

namespace lantern::vk {

GpuTimer::GpuTimer(Context& ctx) : ctx_(ctx) {
    supported_ = ctx.properties().limits.timestampComputeAndGraphics == VK_TRUE &&
                 ctx.properties().limits.timestampPeriod > 0.0f;
    if (!supported_) return;
    VkQueryPoolCreateInfo qi{VK_STRUCTURE_TYPE_QUERY_POOL_CREATE_INFO};
    qi.queryType = VK_QUERY_TYPE_TIMESTAMP;
    qi.queryCount = 2;
    check(vkCreateQueryPool(ctx.device(), &qi, nullptr, &pool_), "vkCreateQueryPool");
}

GpuTimer::~GpuTimer() {
    if (pool_) vkDestroyQueryPool(ctx_.device(), pool_, nullptr);
}

void GpuTimer::record_begin(VkCommandBuffer cmd) {
    if (!supported_) return;
    vkCmdResetQueryPool(cmd, pool_, 0, 2);
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, pool_, 0);
}

void GpuTimer::record_end(VkCommandBuffer cmd) {
    if (!supported_) return;
    vkCmdWriteTimestamp(cmd, VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT, pool_, 1);
}

double GpuTimer::elapsed_ms() const {
    if (!supported_) return 0.0;
    uint64_t t[2] = {0, 0};
    check(vkGetQueryPoolResults(ctx_.device(), pool_, 0, 2, sizeof(t), t, sizeof(uint64_t),
                                VK_QUERY_RESULT_64_BIT | VK_QUERY_RESULT_WAIT_BIT),
          "vkGetQueryPoolResults");
    return double(t[1] - t[0]) * ctx_.properties().limits.timestampPeriod * 1e-6;
}

} // namespace lantern::vk
