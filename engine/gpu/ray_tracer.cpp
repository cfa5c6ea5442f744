#include "gpu/ray_tracer.h"

#include "gpu/scene_kernel.h"

#include "shared/data/bindings.h"
#include "vk/timer.h"

#include "shaders/trace_rays.spv.h"
#include "shaders/trace_rays_bvh8q.spv.h"
#include "shaders/trace_rays_bvh8q_tri.spv.h"

#include <algorithm>
#include <chrono>

namespace lantern::gpu {

RayTracer::RayTracer(vk::Context& ctx, const Scene& scene, BvhLayout layout) : ctx_(ctx) {
    FlatScene flat = flatten_scene(scene);
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat, layout);
    triangles_only_ = flat.sphere_count == 0 && flat.csg_count == 0;
    make_pipeline();
}

RayTracer::RayTracer(vk::Context& ctx, const Scene& scene, const FlatScene& flat, const Bvh& bvh,
                     BvhLayout layout)
    : ctx_(ctx) {
    buffers_ = std::make_unique<SceneBuffers>(ctx, scene, flat, bvh, layout);
    triangles_only_ = flat.sphere_count == 0 && flat.csg_count == 0;
    make_pipeline();
}

RayTracer::~RayTracer() = default;

void RayTracer::make_pipeline() {
    const uint32_t push = sizeof(shader::RayBatchParams);
    KernelSpec spec{"kernels/trace_rays.comp", lantern_spv_trace_rays, sizeof(lantern_spv_trace_rays),
                    TRACE_BINDING_COUNT, push, "trace_rays"};
    if (buffers_->layout() == BvhLayout::bvh8q) {
        // Without spheres, the kernel that has no sphere test (lavapipe runs every branch).
        spec = triangles_only_
                   ? KernelSpec{"kernels/trace_rays_bvh8q_tri.comp", lantern_spv_trace_rays_bvh8q_tri,
                                sizeof(lantern_spv_trace_rays_bvh8q_tri), TRACE_BINDING_COUNT, push,
                                "trace_rays_bvh8q_tri"}
                   : KernelSpec{"kernels/trace_rays_bvh8q.comp", lantern_spv_trace_rays_bvh8q,
                                sizeof(lantern_spv_trace_rays_bvh8q), TRACE_BINDING_COUNT, push,
                                "trace_rays_bvh8q"};
    }
    // Alpha-tested triangles need the kernel compiled with the scene's features (SDF
    // objects are passed over by ray batches, as they always were).
    pipeline_ = make_scene_kernel(ctx_, buffers_->kernel_files(), spec);
}

std::vector<shader::GpuHit> RayTracer::trace(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                             double* device_ms) {
    TraceTimes times;
    auto hits = trace(rays, any_hit, times);
    if (device_ms) *device_ms = times.kernel_ms;
    return hits;
}

std::vector<shader::GpuHit> RayTracer::trace(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                             TraceTimes& times) {
    auto t0 = std::chrono::steady_clock::now();
    vk::Buffer ray_buffer = vk::make_buffer(ctx_, rays, "the rays");
    vk::Buffer hit_buffer(ctx_, std::max<size_t>(rays.size(), 1) * sizeof(shader::GpuHit),
                          "the hits");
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
            pipeline_->record_dispatch(cmd, (count + TRACE_GROUP_SIZE - 1) / TRACE_GROUP_SIZE, 1, 1,
                                       &p);
        }
        timer.record_end(cmd);
    });
    times.kernel_ms = timer.elapsed_ms();
    auto hits = hit_buffer.download_vector<shader::GpuHit>(rays.size());
    times.wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    return hits;
}

} // namespace lantern::gpu
