// wavefront_shade: one bounce of the paths in bin wf.mode (kernels compiled for that
// material type alone: engine/gpu/wavefront.cpp): path_hit at their hit, then the paths
// that go on into the other active queue and the rest into the pixel's sums. Its shadow
// rays wait in the slot's records for the shadow kernel (the slot goes into the shadow
// queue), which ends the path where the shading did.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#define PATH_DEFERRED_SHADOWS 1
#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint bin = WF_COUNT_BIN + wf.mode;
    if (i >= wf_counts[bin]) return;
    uint slot = wf_queue[bin * wf.capacity + i];
    wf_shadow_slot = slot;
    WavefrontPath path = load_path(slot);
    vec3 origin;
    vec3 dir;
    load_ray(slot, origin, dir);
    vec4 h = wf_hits[WF_HIT_VEC4S * slot + 0u];
    uvec4 ids = floatBitsToUint(wf_hits[WF_HIT_VEC4S * slot + 1u]);
    GpuPrimitive prim = hit_primitive(ids.x, ids.y);
    FirstHit aov;
    clear_aov(aov);
    aov.steps = h.w;
    bool more = path_hit(path.st, wf.bounce, h.x, prim, h.y, h.z, origin, dir, path.key, aov);
    if (wf.bounce == 0u) add_aovs(path.pixel, aov);
    if (more) {
        store_ray(slot, origin, dir);
        enqueue(WF_COUNT_ACTIVE + 1u - wf.queue, slot);
    }
    if (wf_shadow_count > 0u) {
        wf_records[shadow_base(slot)] = vec4(
            wf_shadow_throughput, uintBitsToFloat(wf_shadow_count | (more ? 0u : WF_SHADOW_ENDS)));
        enqueue(WF_COUNT_SHADOW, slot);
    }
    if (more || wf_shadow_count > 0u)
        store_path(slot, path);
    else
        finish_path(path);
}
