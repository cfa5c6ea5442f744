// NURBS surfaces tessellated on the GPU (kernels/nurbs_tessellate.comp) by the host's plan
// (geometry/nurbs_tessellation.h), read back as a mesh for the BVH build.
#pragma once

#include "geometry/nurbs_tessellation.h"
#include "vk/context.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

// Keeps its pipeline, so that a scene's surfaces share one kernel compilation.
class NurbsTessellator {
  public:
    explicit NurbsTessellator(vk::Context& ctx);
    ~NurbsTessellator();
    // `kernel_ms`, when given, receives the kernels' device time.
    TriangleMesh run(const NurbsSurface& surface, const NurbsPlan& plan,
                     double* kernel_ms = nullptr);

  private:
    vk::Context& ctx_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

// One surface with a tessellator of its own.
TriangleMesh tessellate_nurbs_on_gpu(vk::Context& ctx, const NurbsSurface& surface,
                                     const NurbsPlan& plan, double* kernel_ms = nullptr);

} // namespace lantern::gpu
