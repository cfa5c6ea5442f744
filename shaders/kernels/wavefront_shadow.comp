// wavefront_shadow: the next-event rays of the vertices just shaded (the shadow queue,
// shared/data/wavefront.h). Each slot's rays are tested in the order the shading made them
// (any hit); the contributions of those that nothing blocks are summed in that order and
// added to the path's radiance times the vertex's throughput, as path_hit adds them when
// it traces its own rays (the megakernel). A path that the shading ended adds its sample.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= wf_counts[WF_COUNT_SHADOW]) return;
    uint slot = wf_queue[WF_COUNT_SHADOW * wf.capacity + i];
    uint base = shadow_base(slot);
    vec4 header = wf_records[base];
    uint info = floatBitsToUint(header.w);
    uint rays = info & ~WF_SHADOW_ENDS;
    vec3 result = vec3(0.0f);
    for (uint k = 0u; k < rays; ++k) {
        uint b = base + 1u + WF_SHADOW_RAY_VEC4S * k;
        vec4 o = wf_records[b];
        vec3 wi = wf_records[b + 1u].xyz;
        if (!trace_occluded(o.xyz, wi, o.w)) result += wf_records[b + 2u].xyz;
    }
    WavefrontPath path = load_path(slot);
    path.st.radiance += header.xyz * result;
    if ((info & WF_SHADOW_ENDS) != 0u)
        finish_path(path);
    else
        wf_state[WF_STATE_VEC4S * slot + 0u] = vec4(path.st.radiance, path.st.prev_pdf);
}
