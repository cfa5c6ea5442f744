// Bezier patches tessellated on the GPU (kernels/bezier_tessellate.comp) by the host's plan
// (geometry/bezier_tessellation.h), read back as a mesh for the BVH build.
#pragma once

#include "geometry/bezier_tessellation.h"
#include "vk/context.h"

namespace lantern::gpu {

// `kernel_ms`, when given, receives the kernels' device time.
TriangleMesh tessellate_on_gpu(vk::Context& ctx, const BezierPatchSet& set,
                               const TessellationPlan& plan, double* kernel_ms = nullptr);

} // namespace lantern::gpu
