// wavefront_extend: the closest hit of every active path's ray (active queue wf.queue).
// A path whose ray missed takes the environment's light and ends; the others go into the
// bin of their hit's material type, with the hit in their slot. The sdf-steps view ends
// every path here with its camera ray's steps.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require
#extension GL_EXT_shader_atomic_int64 : require

#include "kernels/wavefront.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= wf_counts[WF_COUNT_ACTIVE + wf.queue]) return;
    uint slot = wf_queue[wf.queue * wf.capacity + i];
    vec3 origin;
    vec3 dir;
    load_ray(slot, origin, dir);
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
    bool hit = trace_hit(origin, dir, FLOAT_MAX, t, prim_index, instance, u, v);
#ifdef SDF_CONTEXT
    if (wf.bounce == 0u) aov.steps = float(sdf_steps_read());
#endif
#ifdef SDF_CONTEXT
    if (SCENE_RUNS_INTEGRATOR(INTEGRATOR_SDF_STEPS) && frame.integrator == INTEGRATOR_SDF_STEPS) {
        // (steps_view of shared/integrators/path_integrator.h)
        WavefrontPath path = load_path(slot);
        if (hit) aov.depth = t;
        add_sample(path.pixel, steps_color(aov.steps));
        add_aovs(path.pixel, aov);
        return;
    }
#endif
    if (!hit) {
        WavefrontPath path = load_path(slot);
        path_missed(path.st, dir);
        finish_path(path);
        if (wf.bounce == 0u) add_aovs(path.pixel, aov);
        return;
    }
    bin_hit(slot, t, u, v, aov.steps, prim_index, instance);
}
