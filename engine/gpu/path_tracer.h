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
    Image render(const RenderOptions& options, RenderStats* stats = nullptr);
    const SceneBuffers& scene_buffers() const { return *buffers_; }

    // Path samples per dispatch (pixels × samples); smaller keeps real GPUs' watchdogs calm.
    uint64_t dispatch_budget = kDefaultDispatchBudget;

  private:
    vk::Context& ctx_;
    FlatScene flat_;
    std::unique_ptr<SceneBuffers> buffers_;
    std::unique_ptr<vk::ComputePipeline> pipeline_;
};

} // namespace lantern::gpu
