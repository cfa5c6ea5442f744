// The wavefront path tracer's layout (kernels/wavefront_*.comp, engine/gpu/wavefront.cpp):
// its push constants, and where its queues and counters sit in device memory.
//
// A pass renders P pixels (the band's) × S samples as paths numbered j = 0 .. P·S - 1
// (pixel j mod P, sample sample_begin + j / P), in batches of at most `capacity` paths. A
// batch's path i lives in slot i of the state buffers. Each bounce: the extension kernel
// reads the slots of the active queue, finds each ray's closest hit, ends the paths that
// missed and appends the others to the bin of their hit's material type; one shading kernel
// per bin, compiled for that type alone, runs path_hit and appends the paths that go on to
// the other active queue. The shading kernels trace no shadow rays: they write a vertex's
// next-event rays and contributions into the slot's shadow records and append the slot to
// the shadow queue; the shadow kernel tests the rays (any hit), adds what they let through
// to the path's radiance, and ends the paths that the shading ended. Ended paths add their
// sample to the pixel's exact sums with 64-bit atomics, so neither the order of the paths
// nor the batches change a bit.
//
// The Whitted integrator runs the same way with a slot per sample and its ray tree depth
// first (kernels/wavefront_whitted_*.comp): each step the extension traces the top ray of
// every active sample's stack, a miss pops it, and one shading kernel per bin pops the hit
// ray, shades it (its shadow rays traced there: they may be soft) and pushes its reflected
// and refracted rays; samples whose stack is not empty go on to the next step. The host
// runs steps until no sample is active. The sdf-steps view is the first extension alone.
#ifndef LANTERN_SHARED_WAVEFRONT_H
#define LANTERN_SHARED_WAVEFRONT_H
#include "shared/data/accum_window.h"

SHARED_BEGIN

// Bins: one per material type (MATERIAL_* of shared/data/scene_data.h).
const uint WAVEFRONT_BINS = 6u;
const uint WAVEFRONT_GROUP = 64u;

// The counters buffer (uints): the queues' lengths (queue k's at k: the two active queues,
// the bins, the shadow queue), then the stages' indirect dispatches.
const uint WF_COUNT_ACTIVE = 0u;                            // + queue (0 or 1)
const uint WF_COUNT_BIN = 2u;                               // + bin
const uint WF_COUNT_SHADOW = WF_COUNT_BIN + WAVEFRONT_BINS; // the shadow queue
const uint WF_QUEUES = WF_COUNT_SHADOW + 1u;
const uint WF_ARGS = WF_QUEUES;                             // VkDispatchIndirectCommand of the extension
const uint WF_ARGS_BIN = WF_ARGS + 3u;                      // + 3 · bin: of each bin's shading
const uint WF_ARGS_SHADOW = WF_ARGS_BIN + 3u * WAVEFRONT_BINS; // the shadow kernel's
const uint WF_COUNTER_WORDS = WF_ARGS_SHADOW + 3u;

// The queues buffer (uints): queue k at k · capacity.
const uint WF_QUEUE_WORDS_PER_SLOT = WF_QUEUES;

// Per slot, in vec4s.
const uint WF_RAY_VEC4S = 2u;   // origin, direction
const uint WF_STATE_VEC4S = 4u; // (radiance, prev_pdf), (throughput, cone_width),
                                // (sigma, cone_spread), (key.pixel, key.sample_index,
                                // prev_delta, accumulation index) as bits
const uint WF_HIT_VEC4S = 2u;   // (t, u, v, camera-ray steps), (primitive, instance) bits
// A slot's records (wf.slot_records of them). The path tracer's are shadow records: a
// header (throughput at the vertex, then the ray count with WF_SHADOW_ENDS set where the
// path ends there, as bits) and the rays, WF_SHADOW_RAY_VEC4S each: (origin, t_max),
// (direction, 0), (contribution, 0). A vertex makes at most one ray per punctual light and
// one for an emitter or the environment.
const uint WF_SHADOW_RAY_VEC4S = 3u;
const uint WF_SHADOW_ENDS = 0x80000000u;
// The Whitted integrator's are its sample's ray stack (shared/integrators/path_integrator.h
// WhittedRay), WF_WHITTED_RAY_VEC4S each: (origin, depth as bits), (direction, cone width),
// (weight, 0), (sigma, 0). Its slot state is (radiance, the stack's length as bits) in the
// first vec4 and the path's last one; its rays buffer is unused.
const uint WF_WHITTED_RAY_VEC4S = 4u;

// Args kernel modes.
const uint WF_MODE_BEFORE_EXTEND = 0u; // extension's dispatch from the active count; bins and
                                       // the next active queue emptied
const uint WF_MODE_BEFORE_SHADE = 1u;  // each bin's dispatch; the shadow queue emptied
const uint WF_MODE_BEFORE_SHADOW = 2u; // the shadow kernel's dispatch

// 48 bytes of push constants, shared by the wavefront kernels.
struct WavefrontParams {
    uint first;        // the batch's first path of the pass
    uint count;        // paths in the batch
    uint capacity;     // slots (queue length)
    uint bounce;       // the vertex the extension and shading kernels work on
    uint queue;        // the active queue the extension reads (0 or 1)
    uint sample_begin; // the pass's first sample
    uint mode;         // args kernel: WF_MODE_*; shading kernel: its bin
    uint slot_records; // records per slot: shadow rays (path), stack entries (Whitted)
    AccumWindow accum; // the band: its pixels are the pass's P
};
STATIC_ASSERT_SIZE(WavefrontParams, 48);

SHARED_END
#endif
