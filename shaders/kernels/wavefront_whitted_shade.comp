// wavefront_whitted_shade: one step of the Whitted integrator's ray trees for the samples in
// bin wf.mode (kernels compiled for that material type alone: engine/gpu/wavefront.cpp):
// pops the ray that hit, runs whitted_hit at its hit (the local shading traces its own
// shadow rays, which may be soft) and pushes the reflected and refracted rays it returns, as
// the megakernel's whitted_radiance does; then the sample goes on to the next step or ends.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    uint bin = WF_COUNT_BIN + wf.mode;
    if (i >= wf_counts[bin]) return;
    uint slot = wf_queue[bin * wf.capacity + i];
    WhittedSample w = load_whitted(slot);
    w.count -= 1u;
    WhittedRay r = load_whitted_ray(slot, w.count);
    vec4 h = wf_hits[WF_HIT_VEC4S * slot + 0u];
    uvec4 ids = floatBitsToUint(wf_hits[WF_HIT_VEC4S * slot + 1u]);
    GpuPrimitive prim = hit_primitive(ids.x, ids.y);
    FirstHit aov;
    clear_aov(aov);
    aov.steps = h.w;
    WhittedRay refracted;
    WhittedRay reflected;
    uint push = whitted_hit(w.radiance, r, wf.bounce == 0u, h.x, prim, h.y, h.z, w.key, aov,
                            refracted, reflected);
    if (wf.bounce == 0u) add_aovs(w.pixel, aov);
    // (The host sizes the stack to what a sample can fill, at most WHITTED_STACK, beyond
    // which the megakernel drops rays the same way.)
    if ((push & WHITTED_PUSH_REFRACTED) != 0u && w.count < wf.slot_records) {
        store_whitted_ray(slot, w.count, refracted);
        w.count += 1u;
    }
    if ((push & WHITTED_PUSH_REFLECTED) != 0u && w.count < wf.slot_records) {
        store_whitted_ray(slot, w.count, reflected);
        w.count += 1u;
    }
    whitted_step_done(slot, w);
}
