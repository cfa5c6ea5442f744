// Bezier patches tessellated on the GPU (kernels/bezier_tessellate.comp) by the host's plan
// (geometry/bezier_tessellation.h), read back as a mesh for the BVH build.
#pragma once

#include "geometry/bezier_tessellation.h"
#include "vk/context.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

// Keeps its pipeline, so that a scene's patch shapes share one kernel compilation.
class BezierTessellator {
  public:
    explicit BezierTessellator(vk::Context& ctx);
    ~BezierTessellator();
    // `kernel_ms`, when given, receives the kernels' device time.
    TriangleMesh run(const BezierPatchSet& set, const TessellationPlan& plan,
                     double* kernel_ms = nullptr);

  private:
    vk::Context& ctx_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

// One patch set with a tessellator of its own.
TriangleMesh tessellate_on_gpu(vk::Context& ctx, const BezierPatchSet& set,
                               const TessellationPlan& plan, double* kernel_ms = nullptr);

} // namespace lantern::gpu
