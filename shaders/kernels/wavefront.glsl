// What the wavefront kernels share (shared/data/wavefront.h): the path tracer's bindings
// and the stages' state buffers, with the loads and stores of a slot's state, and how an
// ended path adds its sample to the pixel's exact sums (64-bit atomics: paths of one
// pixel may end at the same time in one batch). Included by kernels/wavefront_*.comp after
// their #version and extensions.
#include "shared/data/bindings.h"
#include "shared/data/wavefront.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = WAVEFRONT_GROUP) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_ACCUM) buffer AccumBuffer { int64_t accum_words[]; };
layout(std430, binding = BINDING_AOV) buffer AovBuffer { int64_t aov_words[]; };
layout(std430, binding = BINDING_WF_RAYS) buffer WfRayBuffer { vec4 wf_rays[]; };
layout(std430, binding = BINDING_WF_STATE) buffer WfStateBuffer { vec4 wf_state[]; };
layout(std430, binding = BINDING_WF_HITS) buffer WfHitBuffer { vec4 wf_hits[]; };
layout(std430, binding = BINDING_WF_RECORDS) buffer WfRecordBuffer { vec4 wf_records[]; };
layout(push_constant) uniform PushConstants { WavefrontParams wf; };
#include "kernels/wavefront_queues.glsl"

// The first vec4 of a slot's shadow records.
uint shadow_base(uint slot) { return slot * (1u + WF_SHADOW_RAY_VEC4S * wf.slot_records); }

#ifdef PATH_DEFERRED_SHADOWS
// The shading kernel's side of the deferred shadow rays (shared/integrators/path_integrator.h):
// the slot being shaded, its vertex's throughput and the rays it has recorded (the kernel
// writes the slot's header from them once it knows whether the path goes on).
uint wf_shadow_slot;
vec3 wf_shadow_throughput = vec3(0.0f);
uint wf_shadow_count = 0u;

void defer_shadows_begin(vec3 throughput) { wf_shadow_throughput = throughput; }

void defer_shadow(vec3 o, vec3 wi, float t_max, vec3 contribution) {
    if (wf_shadow_count >= wf.slot_records) return; // (the host sizes the records: never)
    uint b = shadow_base(wf_shadow_slot) + 1u + WF_SHADOW_RAY_VEC4S * wf_shadow_count;
    wf_records[b] = vec4(o, t_max);
    wf_records[b + 1u] = vec4(wi, 0.0f);
    wf_records[b + 2u] = vec4(contribution, 0.0f);
    wf_shadow_count += 1u;
}
#endif

#ifndef WAVEFRONT_NO_SCENE
#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"

// A slot's path: its state, sample key and the accumulation index of its pixel.
struct WavefrontPath {
    PathState st;
    SampleKey key;
    uint pixel; // accum_index of its pixel in the band
};

void store_path(uint slot, WavefrontPath p) {
    wf_state[WF_STATE_VEC4S * slot + 0u] = vec4(p.st.radiance, p.st.prev_pdf);
    wf_state[WF_STATE_VEC4S * slot + 1u] = vec4(p.st.throughput, p.st.cone_width);
    wf_state[WF_STATE_VEC4S * slot + 2u] = vec4(p.st.sigma, p.st.cone_spread);
    wf_state[WF_STATE_VEC4S * slot + 3u] =
        uintBitsToFloat(uvec4(p.key.pixel, p.key.sample_index, p.st.prev_delta ? 1u : 0u, p.pixel));
}

WavefrontPath load_path(uint slot) {
    WavefrontPath p;
    vec4 a = wf_state[WF_STATE_VEC4S * slot + 0u];
    vec4 b = wf_state[WF_STATE_VEC4S * slot + 1u];
    vec4 c = wf_state[WF_STATE_VEC4S * slot + 2u];
    uvec4 d = floatBitsToUint(wf_state[WF_STATE_VEC4S * slot + 3u]);
    p.st.radiance = a.xyz;
    p.st.prev_pdf = a.w;
    p.st.throughput = b.xyz;
    p.st.cone_width = b.w;
    p.st.sigma = c.xyz;
    p.st.cone_spread = c.w;
    p.st.prev_delta = d.z != 0u;
    p.key.pixel = d.x;
    p.key.sample_index = d.y;
    p.key.seed = frame.seed;
    p.key.pad = 0u;
    p.pixel = d.w;
    return p;
}

void store_ray(uint slot, vec3 origin, vec3 dir) {
    wf_rays[WF_RAY_VEC4S * slot + 0u] = vec4(origin, 0.0f);
    wf_rays[WF_RAY_VEC4S * slot + 1u] = vec4(dir, 0.0f);
}

void load_ray(uint slot, out vec3 origin, out vec3 dir) {
    origin = wf_rays[WF_RAY_VEC4S * slot + 0u].xyz;
    dir = wf_rays[WF_RAY_VEC4S * slot + 1u].xyz;
}

void add_exact(uint word, float x) {
    i64vec2 e = exact_from_float(x);
    atomicAdd(accum_words[word], e.x);
    atomicAdd(accum_words[word + 1u], e.y);
}

// An ended sample of the pixel with accumulation index `pixel`: its radiance (black when
// not finite) and one more sample.
void add_sample(uint pixel, vec3 radiance) {
    vec3 c = finite_or_black(radiance);
    uint base = 2u * PATH_SUM_BEAUTY * pixel;
    for (uint k = 0u; k < 3u; ++k) add_exact(base + 2u * k, c[k]);
    atomicAdd(accum_words[base + 2u * PATH_SUM_COUNT], int64_t(1));
}

void finish_path(WavefrontPath p) { add_sample(p.pixel, p.st.radiance); }

// The camera ray's AOVs (bounce 0), as the megakernel adds them.
void add_aovs(uint pixel, FirstHit aov) {
    const uint aovs = PATH_SUM_CHANNELS - PATH_SUM_BEAUTY;
    for (uint k = 0u; k < aovs; ++k) {
        i64vec2 e = exact_from_float(aov_channel(aov, PATH_SUM_BEAUTY + k));
        uint word = 2u * (aovs * pixel + k);
        atomicAdd(aov_words[word], e.x);
        atomicAdd(aov_words[word + 1u], e.y);
    }
}


// An extension's hit: kept in the slot, and the slot into the bin of the hit's material
// type (`steps`: the camera ray's sphere-tracing steps, for its AOV).
void bin_hit(uint slot, float t, float u, float v, float steps, uint prim_index, uint instance) {
    wf_hits[WF_HIT_VEC4S * slot + 0u] = vec4(t, u, v, steps);
    wf_hits[WF_HIT_VEC4S * slot + 1u] = uintBitsToFloat(uvec4(prim_index, instance, 0u, 0u));
    GpuPrimitive prim = hit_primitive(prim_index, instance);
    enqueue(WF_COUNT_BIN + min(hit_material_type(prim, v), WAVEFRONT_BINS - 1u), slot);
}

// ---- the Whitted integrator's stages (kernels/wavefront_whitted_*.comp) ----

// A slot's sample: its radiance so far, its ray stack's length, its key and pixel.
struct WhittedSample {
    vec3 radiance;
    uint count;
    SampleKey key;
    uint pixel;
};

// Whether the kernels run the Whitted integrator's stages (the generation's choice).
bool wavefront_whitted() {
    return SCENE_RUNS_INTEGRATOR(INTEGRATOR_WHITTED) && frame.integrator == INTEGRATOR_WHITTED;
}

void store_whitted(uint slot, WhittedSample w) {
    wf_state[WF_STATE_VEC4S * slot + 0u] = vec4(w.radiance, uintBitsToFloat(w.count));
    wf_state[WF_STATE_VEC4S * slot + 3u] =
        uintBitsToFloat(uvec4(w.key.pixel, w.key.sample_index, 0u, w.pixel));
}

WhittedSample load_whitted(uint slot) {
    WhittedSample w;
    vec4 a = wf_state[WF_STATE_VEC4S * slot + 0u];
    uvec4 d = floatBitsToUint(wf_state[WF_STATE_VEC4S * slot + 3u]);
    w.radiance = a.xyz;
    w.count = floatBitsToUint(a.w);
    w.key.pixel = d.x;
    w.key.sample_index = d.y;
    w.key.seed = frame.seed;
    w.key.pad = 0u;
    w.pixel = d.w;
    return w;
}

// Entry k of the slot's ray stack.
uint whitted_ray_base(uint slot, uint k) {
    return WF_WHITTED_RAY_VEC4S * (slot * wf.slot_records + k);
}

void store_whitted_ray(uint slot, uint k, WhittedRay r) {
    uint b = whitted_ray_base(slot, k);
    wf_records[b] = vec4(r.origin, uintBitsToFloat(r.depth));
    wf_records[b + 1u] = vec4(r.dir, r.cone_width);
    wf_records[b + 2u] = vec4(r.weight, 0.0f);
    wf_records[b + 3u] = vec4(r.sigma, 0.0f);
}

WhittedRay load_whitted_ray(uint slot, uint k) {
    uint b = whitted_ray_base(slot, k);
    vec4 a = wf_records[b];
    vec4 d = wf_records[b + 1u];
    WhittedRay r;
    r.origin = a.xyz;
    r.depth = floatBitsToUint(a.w);
    r.dir = d.xyz;
    r.cone_width = d.w;
    r.weight = wf_records[b + 2u].xyz;
    r.sigma = wf_records[b + 3u].xyz;
    return r;
}

// After a step: a sample with rays left goes into the next step's queue, else into its
// pixel's sums.
void whitted_step_done(uint slot, WhittedSample w) {
    if (w.count > 0u) {
        store_whitted(slot, w);
        enqueue(WF_COUNT_ACTIVE + 1u - wf.queue, slot);
    } else {
        add_sample(w.pixel, w.radiance);
    }
}
#endif
