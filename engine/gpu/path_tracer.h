// Host driver of kernels/pathtrace.comp: progressive accumulation over sample passes, each
// pass split into tiles so that no dispatch exceeds a bounded amount of work.
#pragma once

#include "core/render.h"
#include "gpu/scene_buffers.h"
#include "io/image.h"
#include "vk/pipeline.h"

#include <memory>

namespace lantern::gpu {

class PathTracer {
  public:
    PathTracer(vk::Context& ctx, const Scene& scene);
    ~PathTracer();
    // The image of options.crop (the whole frame by default). A DeviceError during a pass
    // (device lost, out of memory) names the pass and the sizes of its dispatches.
    // `aovs`, when given, receives the first-hit albedo, normal and depth layers.
    Image render(const RenderOptions& options, RenderStats* stats = nullptr,
                 std::vector<ImageLayer>* aovs = nullptr);
    const SceneBuffers& scene_buffers() const { return *buffers_; }

  private:
    vk::Context& ctx_;
    FlatScene flat_;
    std::unique_ptr<SceneBuffers> buffers_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

// RenderOptions::dispatch_budget suited to the device (path samples per dispatch): bounded
// everywhere so that no pass trips a driver watchdog, larger on discrete GPUs.
uint64_t dispatch_budget_for(const vk::Context& ctx);

} // namespace lantern::gpu
