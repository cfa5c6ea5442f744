// The Embree reference twin of gpu::PathTracer: the same integrator
// (shaders/shared/integrators/path_integrator.h) compiled as C++, with Embree answering the ray
// queries, on all cores. Same passes and sample order as the GPU, so the same seed gives
// the same image up to floating-point differences between the two traversals. Both add
// their samples as exact sums (shared/math/exact_sum.h).
#pragma once

#include "core/render.h"
#include "cpu/prepared_scene.h"
#include "io/exact_film.h"
#include "io/image.h"

#include <memory>

namespace lantern::cpu {

class PathTracer {
  public:
    // Keeps a reference to `scene`; `mode` is a shader::INTEGRATOR_* (path, Whitted, steps).
    explicit PathTracer(const PreparedScene& scene, uint32_t mode = shader::INTEGRATOR_PATH);
    ~PathTracer();
    // `aovs`, when given, receives the first-hit albedo, normal and depth layers; `film`,
    // the exact sums they were made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 std::vector<ImageLayer>* aovs = nullptr, ExactFilm* film = nullptr);

  private:
    const PreparedScene& scene_;
    shader::FrameParams frame_;
};

} // namespace lantern::cpu
