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
// The Whitted integrator runs as the same stages over its ray trees, depth first (a stack per
// sample), and the sdf-steps view as the camera rays' extension alone.
#pragma once

#include "core/render.h"
#include "gpu/passes.h"
#include "gpu/prepared_scene.h"
#include "vk/pipeline.h"

#include "shared/data/wavefront.h"

#include <cstdint>
#include <memory>
#include <vector>

namespace lantern::gpu {

class Wavefront {
  public:
    // The kernels for `scene` (compiled now) and `integrator` (INTEGRATOR_PATH, _WHITTED or
    // _SDF_STEPS); `frame` is the frame buffer the path tracer binds (with that integrator).
    Wavefront(const PreparedScene& scene, const vk::Buffer& frame, uint32_t integrator);
    ~Wavefront();

    // Slots for passes of up to `paths` paths (band pixels × samples per pass), at most
    // `limit` (0: wavefront_batch_limit); allocates on first use or growth, keeps fewer slots
    // when the limit shrinks. Then binds the accumulation buffers.
    void prepare(uint64_t paths, uint32_t limit, const vk::Buffer& accum, const vk::Buffer& aov);

    // Runs one pass over `band` (the accumulation buffers' window): samples [begin, begin +
    // count) of each of its pixels, in one submission, or for the Whitted integrator in as many
    // as its ray trees take (each after reading back whether any sample is still active).
    void run(const PixelRect& band, uint32_t begin, uint32_t count, const Submit& submit) const;

    uint32_t capacity() const { return capacity_; }
    // Device bytes of the stages' state (slots, queues, counters).
    uint64_t state_bytes() const;

  private:
    // One run of at most 2^31 paths: samples [begin, begin + count) of the band's pixels.
    void record_run(VkCommandBuffer cmd, const PixelRect& band, uint32_t begin, uint32_t count) const;
    void run_whitted(const PixelRect& band, uint32_t begin, uint32_t count, const Submit& submit) const;
    // The stages of one step (bounce) of the batch `p` names.
    void record_step(VkCommandBuffer cmd, shader::WavefrontParams& p, uint32_t step) const;
    // The length of active queue `queue` (read back from the device).
    uint32_t active_count(uint32_t queue) const;

    const PreparedScene& scene_;
    const vk::Buffer& frame_;
    uint32_t integrator_;
    std::unique_ptr<vk::ComputePipeline> generate_, extend_, shadow_, args_;
    std::vector<uint32_t> bins_; // material types the scene has
    std::vector<std::unique_ptr<vk::ComputePipeline>> shade_; // per entry of bins_
    uint32_t slot_records_;  // records per slot (shared/data/wavefront.h)
    uint32_t record_vec4s_;  // their size
    uint32_t capacity_ = 0;  // slots a batch uses
    uint32_t allocated_ = 0; // slots the buffers hold
    vk::Buffer rays_, state_, hits_, queues_, counts_, records_;
};

// The most paths the wavefront keeps in flight on `ctx`'s device.
uint32_t wavefront_batch_limit(const vk::Context& ctx);

} // namespace lantern::gpu
