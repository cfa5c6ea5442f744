// Host driver of kernels/trace_rays*.comp: closest-hit or any-hit queries for a ray batch
// over one BVH layout (trace_rays: bvh2; trace_rays_bvh8q, or trace_rays_bvh8q_tri for
// scenes without spheres: bvh8q), split into dispatches within the device's group-count
// limit.
#pragma once

#include "gpu/scene_buffers.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

// Times of one batch: the kernels by GPU timestamps, and the whole call by the wall clock
// (ray upload, dispatches, hit read-back).
struct TraceTimes {
    double kernel_ms = 0.0;
    double wall_ms = 0.0;
};

class RayTracer {
  public:
    RayTracer(vk::Context& ctx, const Scene& scene, BvhLayout layout = kDefaultBvhLayout);
    // Over a canonical BVH built elsewhere.
    RayTracer(vk::Context& ctx, const Scene& scene, const FlatScene& flat, const Bvh& bvh,
              BvhLayout layout);
    ~RayTracer();

    // Hits carry the global primitive id (INVALID_ID on a miss; for any-hit, 0 when
    // occluded). `device_ms` receives the kernel time from GPU timestamps.
    std::vector<shader::GpuHit> trace(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                      double* device_ms = nullptr);
    std::vector<shader::GpuHit> trace(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                      TraceTimes& times);
    const SceneBuffers& scene_buffers() const { return *buffers_; }
    BvhLayout layout() const { return buffers_->layout(); }

  private:
    void make_pipeline();

    vk::Context& ctx_;
    std::unique_ptr<SceneBuffers> buffers_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
    bool triangles_only_ = false;
};

} // namespace lantern::gpu
