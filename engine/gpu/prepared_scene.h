// The scene prepared once for the GPU: flattened (render/flat_scene.h), its BVH built and
// converted to one GPU layout, and everything uploaded (SceneBuffers). Every GPU integrator
// of engine/integrator borrows one, so rendering a scene with two integrators builds its BVH
// once; kernels compiled for its SDF functions are cached by hash (vk::compile_kernel).
#pragma once

#include "gpu/scene_buffers.h"

#include <memory>

namespace lantern::gpu {

class PreparedScene {
  public:
    // Keeps references to `ctx` and `scene`, which must outlive it.
    PreparedScene(vk::Context& ctx, const Scene& scene, BvhLayout layout = kDefaultBvhLayout);
    PreparedScene(vk::Context&, Scene&&, BvhLayout = kDefaultBvhLayout) = delete; // would dangle
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    vk::Context& ctx() const { return ctx_; }
    const Scene& scene() const { return scene_; }
    const FlatScene& flat() const { return flat_; }
    const SceneBuffers& buffers() const { return *buffers_; }
    const shader::FrameParams& frame() const { return buffers_->frame(); }

  private:
    vk::Context& ctx_;
    const Scene& scene_;
    FlatScene flat_;
    std::unique_ptr<SceneBuffers> buffers_;
};

} // namespace lantern::gpu
