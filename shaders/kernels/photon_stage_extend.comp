// photon_stage_extend: the closest hit of every active photon (active queue wf.queue); a
// photon that missed ends, the others go into the bin of their hit's material type with the
// hit in their slot.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "kernels/photon_stages.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= wf_counts[WF_COUNT_ACTIVE + wf.queue]) return;
    uint slot = wf_queue[wf.queue * wf.capacity + i];
    vec4 o = ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 0u];
    vec4 d = ps_state[PHOTON_STAGE_STATE_VEC4S * slot + 1u];
    float t;
    uint prim_index;
    uint instance;
    float u;
    float v;
    if (!trace_hit(o.xyz, d.xyz, FLOAT_MAX, t, prim_index, instance, u, v)) return;
    ps_hits[WF_HIT_VEC4S * slot + 0u] = vec4(t, u, v, 0.0f);
    ps_hits[WF_HIT_VEC4S * slot + 1u] = uintBitsToFloat(uvec4(prim_index, instance, 0u, 0u));
    GpuPrimitive prim = hit_primitive(prim_index, instance);
    enqueue(WF_COUNT_BIN + min(hit_material_type(prim, v), WAVEFRONT_BINS - 1u), slot);
}
