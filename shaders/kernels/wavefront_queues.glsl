// The stages' queues and their counters (shared/data/wavefront.h), shared by the path
// tracer's stages (kernels/wavefront.glsl) and the photon tracer's
// (kernels/photon_stages.glsl), which provide `wf` (WavefrontParams) as push constants.
layout(std430, binding = BINDING_WF_QUEUES) buffer WfQueueBuffer { uint wf_queue[]; };
layout(std430, binding = BINDING_WF_COUNTS) buffer WfCountBuffer { uint wf_counts[]; };

// Appends slot to queue `queue` (0, 1: active; WF_COUNT_BIN + b: bin b; WF_COUNT_SHADOW).
void enqueue(uint queue, uint slot) {
    uint i = atomicAdd(wf_counts[queue], 1u);
    wf_queue[queue * wf.capacity + i] = slot;
}
