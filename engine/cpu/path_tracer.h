// The Embree reference twin of gpu::PathTracer: the same integrator
// (shaders/shared/path_integrator.h) compiled as C++, with Embree answering the ray
// queries, on all cores. Same passes and sample order as the GPU, so the same seed gives
// the same image up to floating-point differences between the two traversals.
#pragma once

#include "core/render.h"
#include "cpu/embree_scene.h"
#include "io/image.h"

#include <memory>

namespace lantern::cpu {

class PathTracer {
  public:
    explicit PathTracer(const Scene& scene);
    ~PathTracer();
    // `aovs`, when given, receives the first-hit albedo, normal and depth layers.
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 std::vector<ImageLayer>* aovs = nullptr);
    const EmbreeScene& embree() const { return *embree_; }

  private:
    FlatScene flat_;
    shader::FrameParams frame_;
    std::unique_ptr<EmbreeScene> embree_;
};

} // namespace lantern::cpu
