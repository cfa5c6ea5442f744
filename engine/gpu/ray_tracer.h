// Host driver of kernels/trace_rays.comp: closest-hit or any-hit queries for a ray batch,
// split into dispatches within the device's group-count limit.
#pragma once

#include "gpu/scene_buffers.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class RayTracer {
  public:
    RayTracer(vk::Context& ctx, const Scene& scene);
    ~RayTracer();

    // Hits carry the global primitive id (INVALID_ID on a miss). `device_ms` receives the
    // kernel time from GPU timestamps.
    std::vector<shader::GpuHit> trace(const std::vector<shader::GpuRay>& rays, bool any_hit,
                                      double* device_ms = nullptr);
    const SceneBuffers& scene_buffers() const { return *buffers_; }

  private:
    vk::Context& ctx_;
    std::unique_ptr<SceneBuffers> buffers_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

} // namespace lantern::gpu
