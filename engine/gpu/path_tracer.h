// Host driver of kernels/pathtrace.comp: progressive accumulation over sample passes, each
// pass split into tiles so that no dispatch exceeds a bounded amount of work. The kernel runs
// path tracing, the notes' Whitted ray tracer or the SDF step-count view, as `mode` says
// (shader::INTEGRATOR_*); path tracing also runs as a wavefront of kernels (gpu/wavefront.h,
// RenderOptions::path_kernel). Its Embree twin is cpu::PathTracer.
#pragma once

#include "core/render.h"
#include "gpu/prepared_scene.h"
#include "gpu/wavefront.h"
#include "io/exact_film.h"
#include "io/image.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class PathTracer {
  public:
    // Keeps a reference to `scene`.
    PathTracer(const PreparedScene& scene, uint32_t mode = shader::INTEGRATOR_PATH);
    ~PathTracer();
    // The image of options.crop (the whole frame by default). A DeviceError during a pass
    // (device lost, out of memory) names the pass and the sizes of its dispatches.
    // `aovs`, when given, receives the first-hit albedo, normal and depth layers; `film`,
    // the exact sums they were made from (io/exact_film.h).
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 std::vector<ImageLayer>* aovs = nullptr, ExactFilm* film = nullptr);

  private:
    // The kernels `options` ask for, compiled on first use.
    bool use_wavefront(const RenderOptions& options);

    const PreparedScene& scene_;
    uint32_t mode_;
    shader::FrameParams frame_;
    vk::Buffer frame_buffer_; // the scene's frame parameters with this mode
    std::unique_ptr<vk::ComputePipeline> pipeline_; // the megakernel
    std::unique_ptr<Wavefront> wavefront_;
};

// What PathKernel::automatic runs for `flat` on `ctx`'s device: the faster kernel there as
// measured (on a CPU device, the wavefront for scenes of at least kWavefrontMaterialTypes
// material types, for scenes with SDF objects where `sdf_rule` (the path integrator's
// stages measured faster there; Whitted's and the photon tracer's did not), and for a
// process's one render of fewer than kWavefrontOneRenderSamples samples
// (`one_render_samples`, 0: not one render), whose megakernel creation would cost more than
// its faster paths gain; else the megakernel; the megakernel on GPUs), or
// LANTERN_PATH_KERNEL (mega, wavefront) when set.
constexpr int kWavefrontMaterialTypes = 4;
constexpr uint64_t kWavefrontOneRenderSamples = 4'000'000;
PathKernel default_path_kernel(const vk::Context& ctx, const FlatScene& flat,
                               uint64_t one_render_samples = 0, bool sdf_rule = true);

// RenderOptions::dispatch_budget suited to the device (path samples per dispatch): bounded
// everywhere so that no pass trips a driver watchdog, larger on discrete GPUs.
uint64_t dispatch_budget_for(const vk::Context& ctx);

} // namespace lantern::gpu
