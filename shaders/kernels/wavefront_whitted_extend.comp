// wavefront_whitted_extend: one step of the Whitted integrator's ray trees
// (shared/data/wavefront.h): the closest hit of the top ray of every active sample's stack
// (active queue wf.queue). A ray that missed takes the environment's light and is popped,
// and the sample goes on to the next step or ends; a ray that hit puts its sample into the
// bin of the hit's material type, with the hit in its slot.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= wf_counts[WF_COUNT_ACTIVE + wf.queue]) return;
    uint slot = wf_queue[wf.queue * wf.capacity + i];
    WhittedSample w = load_whitted(slot);
    WhittedRay r = load_whitted_ray(slot, w.count - 1u);
    float t;
    uint prim_index;
    uint instance;
    float u;
    float v;
    FirstHit aov;
    clear_aov(aov);
#ifdef SDF_CONTEXT
    if (wf.bounce == 0u) sdf_steps_reset();
#endif
    bool hit = trace_hit(r.origin, r.dir, FLOAT_MAX, t, prim_index, instance, u, v);
#ifdef SDF_CONTEXT
    if (wf.bounce == 0u) aov.steps = float(sdf_steps_read());
#endif
    if (!hit) {
        whitted_missed(w.radiance, r);
        w.count -= 1u;
        if (wf.bounce == 0u) add_aovs(w.pixel, aov);
        whitted_step_done(slot, w);
        return;
    }
    bin_hit(slot, t, u, v, aov.steps, prim_index, instance);
}
