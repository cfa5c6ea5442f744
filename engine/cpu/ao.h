// The Embree twin of gpu::AmbientOcclusion: the same G-buffer, ray-traced AO and SSAO code
// (shaders/shared/integrators/gbuffer.h, ao.h, ssao.h) compiled as C++, with Embree answering the ray
// queries, on all cores. Same random numbers as the GPU, so the two differ only where the
// traversals disagree about a ray.
#pragma once

#include "core/render.h"
#include "cpu/prepared_scene.h"
#include "film/ao_frame.h"
#include "shared/data/ao_data.h"

#include <memory>

namespace lantern::cpu {

class AmbientOcclusion {
  public:
    explicit AmbientOcclusion(const PreparedScene& scene); // keeps a reference
    ~AmbientOcclusion();

    const AoSettings& settings() const { return settings_; }
    // The G-buffer of the whole frame, built on first use.
    const std::vector<shader::GpuGBufferTexel>& gbuffer();
    // SSAO of the whole frame, with the GPU's kernel and blur.
    AoFrame ssao(RenderStats* stats = nullptr);
    // Ray-traced AO of options.crop (the whole frame by default; 1 elsewhere): options.spp
    // samples of settings().samples rays per pixel, in the GPU driver's passes.
    AoFrame rtao(const RenderOptions& options, RenderStats* stats = nullptr);

  private:
    struct Context;
    Context make_context() const;

    const PreparedScene& scene_;
    AoSettings settings_;
    shader::FrameParams frame_;
    std::vector<shader::GpuGBufferTexel> gbuffer_;
    std::vector<uint8_t> hit_;
};

} // namespace lantern::cpu
