// trace_rays: closest-hit or any-hit queries for a batch of rays (tests, benchmark).
// Inputs: the scene buffers and `rays`. Output: `hits` (global primitive id, t, u, v; prim
// = INVALID_ID on a miss). Parameters: the batch range and the mode.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/bindings.h"

layout(local_size_x = TRACE_GROUP_SIZE) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_RAYS) readonly buffer RayBuffer { GpuRay rays[]; };
layout(std430, binding = BINDING_HITS) writeonly buffer HitBuffer { GpuHit hits[]; };
layout(push_constant) uniform PushConstants { RayBatchParams batch; };

#include "common/bvh_traverse.glsl"

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= batch.ray_count) return;
    i += batch.ray_begin;
    GpuRay ray = rays[i];
    float t;
    uint prim_index;
    float u;
    float v;
    GpuHit hit;
    hit.t = ray.direction_tmax.w;
    hit.prim = INVALID_ID;
    hit.u = 0.0f;
    hit.v = 0.0f;
    if (bvh_traverse(vec3(ray.origin_tmin), vec3(ray.direction_tmax), ray.direction_tmax.w,
                     batch.any_hit != 0u, t, prim_index, u, v)) {
        hit.t = t;
        hit.prim = prim_global_id(primitives[prim_index]);
        hit.u = u;
        hit.v = v;
    }
    hits[i] = hit;
}
