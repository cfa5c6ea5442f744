// The Embree reference twin of gpu::PathTracer: the same integrator
// (shaders/shared/integrators/path_integrator.h) compiled as C++, with Embree answering the ray
// queries, on all cores. Same passes and sample order as the GPU, so the same seed gives
// the same image up to floating-point differences between the two traversals.
#pragma once

#include "core/render.h"
#include "cpu/prepared_scene.h"
#include "io/image.h"

#include <memory>

namespace lantern::cpu {

class PathTracer {
  public:
    // Keeps a reference to `scene`; `mode` is a shader::INTEGRATOR_* (path, Whitted, steps).
    explicit PathTracer(const PreparedScene& scene, uint32_t mode = shader::INTEGRATOR_PATH);
    ~PathTracer();
    // `aovs`, when given, receives the first-hit albedo, normal and depth layers.
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 std::vector<ImageLayer>* aovs = nullptr);

  private:
    const PreparedScene& scene_;
    shader::FrameParams frame_;
};

} // namespace lantern::cpu
