// Ordered, stack-based traversal of the bvh2 layout (shared/data/bvh_node.h), in closest-hit
// and any-hit modes. Expects buffers `nodes` and `primitives` to be declared. Provides the
// two queries the integrators call: trace_closest and trace_occluded.

#include "shared/data/bvh_node.h"
#include "shared/math/intersect.h"

// A leaf primitive of the scene's BVH (or, with instances, of a mesh's: only triangles).
bool bvh2_test_primitive(uint i, vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
                         out float u, out float v, out uint hit_index, out uint hit_instance) {
    hit_index = i;
    hit_instance = INVALID_ID;
    bool hit;
#if SCENE_CSG
    // (A CSG shape's record is no triangle: only its own test runs.)
    if (prim_kind(primitives[i]) == PRIM_CSG)
        hit = csg_intersect_primitive(primitives[i], origin, dir, t_max, t, u, v);
    else
#endif
#if SDF_OBJECT_COUNT > 0
        hit = prim_kind(primitives[i]) == PRIM_SDF
                  ? !sdf_skip_objects &&
                        sdf_intersect_primitive(primitives[i], origin, dir, t_max, t, u, v)
                  : intersect_primitive(primitives[i], origin, dir, t_max, t, u, v);
#else
        hit = intersect_primitive(primitives[i], origin, dir, t_max, t, u, v);
#endif
#if SCENE_ALPHA_TESTED
    if (hit && prim_alpha_tested(primitives[i])) hit = alpha_passes(primitives[i], u, v, dir);
#endif
    return hit;
}

#if SCENE_INSTANCED
// Instances (two-level BVH, docs/architecture.md "Instances"): an instance's leaf holds the
// root of its mesh's BVH in p0.x; the walk goes on below it with the ray in the mesh's space
// (shared/integrators/instance.h).
#define BVH2_WALK bvh2_walk_mesh
#define BVH2_TEST bvh2_test_primitive
#include "common/bvh2_walk.glsl"
#undef BVH2_WALK
#undef BVH2_TEST
#endif

bool bvh2_test_scene(uint i, vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
                     out float u, out float v, out uint hit_index, out uint hit_instance) {
#if SCENE_INSTANCED
    if (prim_kind(primitives[i]) == PRIM_INSTANCE) {
        uint gid = prim_global_id(primitives[i]);
        uint mesh_instance;
        hit_instance = gid;
        return bvh2_walk_mesh(floatBitsToUint(primitives[i].p0.x), instance_to_object(gid, origin),
                              instance_vector_to_object(gid, dir), t_max, any_hit, t, hit_index,
                              u, v, mesh_instance);
    }
#endif
    return bvh2_test_primitive(i, origin, dir, t_max, any_hit, t, u, v, hit_index, hit_instance);
}
#define BVH2_WALK bvh2_walk_scene
#define BVH2_TEST bvh2_test_scene
#include "common/bvh2_walk.glsl"
#undef BVH2_WALK
#undef BVH2_TEST

// Both modes in one call (what kernels/trace_rays_body.glsl uses).
bool bvh_trace(vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
               out uint prim_index, out float u, out float v, out uint instance) {
    return bvh2_walk_scene(0u, origin, dir, t_max, any_hit, t, prim_index, u, v, instance);
}

// The primitive a hit's `prim_index` names.
GpuPrimitive traced_primitive(uint prim_index) { return primitives[prim_index]; }

#include "common/trace_queries.glsl"
