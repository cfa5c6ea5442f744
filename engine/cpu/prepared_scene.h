// The scene prepared once for the Embree reference: flattened (render/flat_scene.h), its
// frame parameters, and the Embree scene over it. Every Embree integrator of
// engine/integrator borrows one, so rendering a scene with two integrators builds its Embree
// BVH once.
#pragma once

#include "cpu/embree_scene.h"
#include "cpu/scene_context.h"

#include <memory>

namespace lantern::cpu {

class PreparedScene {
  public:
    // Keeps a reference to `scene`, which must outlive it.
    explicit PreparedScene(const Scene& scene);
    explicit PreparedScene(Scene&&) = delete; // would dangle
    PreparedScene(const PreparedScene&) = delete;
    PreparedScene& operator=(const PreparedScene&) = delete;

    const Scene& scene() const { return scene_; }
    const FlatScene& flat() const { return flat_; }
    const shader::FrameParams& frame() const { return frame_; }
    const EmbreeScene& embree() const { return *embree_; }
    // The scene arrays and Embree's queries, as the shared code's C++ contexts want them.
    SceneContext context(const shader::FrameParams& frame) const {
        return make_scene_context(frame, flat_, *embree_);
    }
    SceneContext context() const { return context(frame_); }

  private:
    const Scene& scene_;
    FlatScene flat_;
    shader::FrameParams frame_;
    std::unique_ptr<EmbreeScene> embree_;
};

} // namespace lantern::cpu
