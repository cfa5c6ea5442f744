// Host driver of the wavefront path tracer (kernels/wavefront_*.comp, layout in
// shared/data/wavefront.h): the same path integrator as kernels/pathtrace.comp (the
// megakernel), split into stages over queues in device memory: camera rays; closest hits;
// shading binned by material type, one kernel per type the scene has, each compiled for that
// type alone; next-event estimation's shadow rays (any hit) for the vertices just shaded;
// the next bounce's queue. Queue lengths are counted by atomics and each stage
// is launched by an indirect dispatch, so the host records a pass once and never reads a
// count back. Path state lives in slots of a batch whose size bounds the memory for any
// frame; a pass runs its paths in batches. Ended paths add their samples with 64-bit
// atomics: the sums are exact integers, so the image does not depend on the order.
#pragma once

#include "core/render.h"
#include "gpu/prepared_scene.h"
#include "vk/pipeline.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace lantern::gpu {

class Wavefront {
  public:
    // The kernels for `scene` (compiled now); `frame` is the frame buffer the path tracer
    // binds (its integrator must be INTEGRATOR_PATH).
    Wavefront(const PreparedScene& scene, const vk::Buffer& frame);
    ~Wavefront();

    // Slots for passes of up to `paths` paths (band pixels × samples per pass), at most
    // `limit` (0: wavefront_batch_limit); allocates on first use or growth, keeps fewer slots
    // when the limit shrinks. Then binds the accumulation buffers.
    void prepare(uint64_t paths, uint32_t limit, const vk::Buffer& accum, const vk::Buffer& aov);

    // Records one pass over `band` (the accumulation buffers' window): samples
    // [begin, begin + count) of each of its pixels.
    void record(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin, uint32_t count) const;

    uint32_t capacity() const { return capacity_; }
    // Device bytes of the stages' state (slots, queues, counters).
    uint64_t state_bytes() const;

  private:
    // One run of at most 2^31 paths: samples [begin, begin + count) of the band's pixels.
    void record_run(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin, uint32_t count) const;

    const PreparedScene& scene_;
    const vk::Buffer& frame_;
    std::unique_ptr<vk::ComputePipeline> generate_, extend_, shadow_, args_;
    std::vector<uint32_t> bins_; // material types the scene has
    std::vector<std::unique_ptr<vk::ComputePipeline>> shade_; // per entry of bins_
    uint32_t shadow_rays_;   // shadow records per slot
    uint32_t capacity_ = 0;  // slots a batch uses
    uint32_t allocated_ = 0; // slots the buffers hold
    vk::Buffer rays_, state_, hits_, queues_, counts_, shadows_;
};

// The most paths the wavefront keeps in flight on `ctx`'s device.
uint32_t wavefront_batch_limit(const vk::Context& ctx);

} // namespace lantern::gpu
