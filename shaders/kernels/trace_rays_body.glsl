// trace_rays: closest-hit or any-hit queries for a batch of rays (tests, benchmark), over
// the BVH layout the including kernel selects (BVH_LAYOUT, shared/data/bvh_node.h).
// Inputs: the scene buffers and `rays`. Output: `hits` (global primitive id, t, u, v; prim
// = INVALID_ID on a miss; any-hit: prim = the id of some occluder). Parameters: the batch
// range and the mode.
#include "shared/data/bindings.h"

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
    vec3 origin = vec3(ray.origin_tmin);
    vec3 dir = vec3(ray.direction_tmax);
    float t_max = ray.direction_tmax.w;
    GpuHit hit;
    hit.t = t_max;
    hit.prim = INVALID_ID;
    hit.u = 0.0f;
    hit.v = 0.0f;
    float t;
    uint prim_index;
    float u;
    float v;
    uint instance; // (an instance's triangle reports its mesh's global id)
    bool found = bvh_trace(origin, dir, t_max, batch.any_hit != 0u, t, prim_index, u, v, instance);
    if (found && batch.any_hit == 0u) {
        hit.t = t;
        hit.prim = prim_global_id(traced_primitive(prim_index));
        hit.u = u;
        hit.v = v;
    } else if (found) {
        hit.prim = 0u;
    }
    hits[i] = hit;
}
