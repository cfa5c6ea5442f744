// Host driver of the ambient-occlusion kernels: the G-buffer (kernels/gbuffer), SSAO and
// its depth-aware blur (kernels/ssao, kernels/ssao_blur) and ray-traced AO from the
// G-buffer's points (kernels/rtao). Every stage is dispatched in tiles of at most
// kTileSize² pixels, ray-traced AO also in sample passes of bounded size, and timed with
// GPU timestamps. The Embree twin is cpu::AmbientOcclusion.
#pragma once

#include "core/render.h"
#include "gpu/prepared_scene.h"
#include "film/ao_frame.h"
#include "shared/data/ao_data.h"
#include "vk/buffer.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class AmbientOcclusion {
  public:
    explicit AmbientOcclusion(const PreparedScene& scene); // keeps a reference
    ~AmbientOcclusion();

    // The scene's AO settings with their automatic values resolved.
    const AoSettings& settings() const { return settings_; }

    // The G-buffer of the whole frame; built once, on first use by any stage.
    std::vector<shader::GpuGBufferTexel> gbuffer();
    // SSAO of the whole frame. stats->device_ms: the SSAO and blur kernels (the G-buffer
    // apart, see gbuffer_ms).
    AoFrame ssao(RenderStats* stats = nullptr);
    // Ray-traced AO of options.crop (the whole frame by default; 1 elsewhere): options.spp
    // samples of settings().samples rays per pixel. stats->device_ms: the rtao kernel.
    AoFrame rtao(const RenderOptions& options, RenderStats* stats = nullptr);

    double gbuffer_ms() const { return gbuffer_ms_; } // of the last G-buffer build
    void invalidate_gbuffer() { gbuffer_ready_ = false; } // the benchmark rebuilds it

  private:
    void ensure_gbuffer();
    AoFrame frame_from(const std::vector<float>& values) const;

    const PreparedScene& scene_;
    vk::Context& ctx_;
    AoSettings settings_;
    vk::Buffer gbuffer_, ao_accum_, ssao_raw_, ssao_;
    std::unique_ptr<vk::ComputePipeline> gbuffer_pipeline_, ssao_pipeline_, blur_pipeline_,
        rtao_pipeline_;
    std::vector<uint8_t> hit_; // from the G-buffer
    bool gbuffer_ready_ = false;
    double gbuffer_ms_ = 0.0;
};

} // namespace lantern::gpu
