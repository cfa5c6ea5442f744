// photon_stage_scatter: bounce wf.bounce of the photons in bin wf.mode (kernels compiled for
// that material type alone: engine/gpu/photon_mapper.cpp): photon_hit stores and scatters
// each, and those that go on enter the other active queue.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "kernels/photon_stages.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint bin = WF_COUNT_BIN + wf.mode;
    if (i >= wf_counts[bin]) return;
    uint slot = wf_queue[bin * wf.capacity + i];
    PhotonPath path = load_photon_path(slot);
    vec4 h = ps_hits[WF_HIT_VEC4S * slot + 0u];
    uvec4 ids = floatBitsToUint(ps_hits[WF_HIT_VEC4S * slot + 1u]);
    GpuPrimitive prim = hit_primitive(ids.x, ids.y);
    if (!photon_hit(params, params.photon_begin + slot, frame.seed, wf.bounce, path, h.x, prim,
                    h.y, h.z))
        return;
    store_photon_path(slot, path);
    enqueue(WF_COUNT_ACTIVE + 1u - wf.queue, slot);
}
