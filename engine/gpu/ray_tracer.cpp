#include "gpu/ray_tracer.h"

#include "shared/bindings.h"
#include "vk/timer.h"

#include "shaders/trace_rays.spv.h"

#include <algorithm>

namespace lantern::gpu {

RayTracer::RayTracer(vk::Context& ctx, const Scene& scene) : ctx_(ctx) {
    FlatScene flat = flatten_scene(scene);
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat);
    pipeline_ = std::make_unique<vk::ComputePipeline>(ctx, lantern_spv_trace_rays,
                                                      sizeof(lantern_spv_trace_rays),
                                                      TRACE_BINDING_COUNT,
                                                      sizeof(shader::RayBatchParams), "trace_rays");
}

RayTracer::~RayTracer() = default;

std::vector<shader::GpuHit> RayTracer::trace(const std::vector<shader::GpuRay>& rays,
                                             bool any_hit, double* device_ms) {
    vk::Buffer ray_buffer = vk::make_buffer(ctx_, rays, "the rays");
    vk::Buffer hit_buffer(ctx_, std::max<size_t>(rays.size(), 1) * sizeof(shader::GpuHit), "the hits");
    auto bindings = buffers_->bindings();
    bindings.push_back(&ray_buffer);
    bindings.push_back(&hit_buffer);
    pipeline_->bind(bindings);

    const uint64_t max_rays = uint64_t(vk::max_groups_per_dispatch(ctx_)) * TRACE_GROUP_SIZE;
    vk::GpuTimer timer(ctx_);
    ctx_.submit_and_wait([&](VkCommandBuffer cmd) {
        timer.record_begin(cmd);
        for (uint64_t begin = 0; begin < rays.size(); begin += max_rays) {
            uint32_t count = uint32_t(std::min<uint64_t>(max_rays, rays.size() - begin));
            shader::RayBatchParams p{uint32_t(begin), count, any_hit ? 1u : 0u, 0u};
            pipeline_->record_dispatch(cmd, (count + TRACE_GROUP_SIZE - 1) / TRACE_GROUP_SIZE, 1,
                                       1, &p);
        }
        timer.record_end(cmd);
    });
    if (device_ms) *device_ms = timer.elapsed_ms();
    return hit_buffer.download_vector<shader::GpuHit>(rays.size());
}

} // namespace lantern::gpu
