// Implicit surfaces polygonised on the GPU (kernels/implicit_polygonise.comp) by the notes'
// octree, level by level, read back as a mesh for the BVH build.
#pragma once

#include "geometry/implicit_polygonise.h"
#include "vk/context.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class ImplicitPolygoniser {
  public:
    explicit ImplicitPolygoniser(vk::Context& ctx);
    ~ImplicitPolygoniser();
    // `kernel_ms`, when given, receives the kernels' device time. InputError naming `source`
    // beyond the memory budget; DeviceError beyond the device's buffers.
    TriangleMesh run(const ImplicitSurface& surface, const ImplicitPlan& plan,
                     const std::string& source, double* kernel_ms = nullptr);

  private:
    vk::Context& ctx_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

} // namespace lantern::gpu
