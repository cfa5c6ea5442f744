// Ordered, stack-based traversal of the bvh2 layout (shared/data/bvh_node.h), in closest-hit
// and any-hit modes. Expects buffers `nodes` and `primitives` to be declared. Provides the
// two queries the integrators call: trace_closest and trace_occluded.

#include "shared/data/bvh_node.h"
#include "shared/math/intersect.h"

// Returns whether anything was hit in (0, t_max); `prim_index` indexes `primitives`.
bool bvh2_traverse(vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
                  out uint prim_index, out float u, out float v) {
    vec3 inv_dir = safe_inverse(dir);
    uint stack[BVH_STACK_SIZE];
    uint sp = 0u;
    uint node_index = 0u;
    t = t_max;
    prim_index = INVALID_ID;
    u = 0.0f;
    v = 0.0f;
    while (true) {
        GpuBvhNode node = nodes[node_index];
        float t_left;
        float t_right;
        bool hit_left = intersect_box(vec3(node.left_min), vec3(node.left_max), origin, inv_dir,
                                      t, t_left);
        bool hit_right = intersect_box(vec3(node.right_min), vec3(node.right_max), origin,
                                       inv_dir, t, t_right);
        uint left = floatBitsToUint(node.left_min.w);
        uint right = floatBitsToUint(node.right_min.w);
        uint left_count = floatBitsToUint(node.left_max.w);
        uint right_count = floatBitsToUint(node.right_max.w);
        // Leaves are intersected at once; only inner children go on with the walk.
        for (int side = 0; side < 2; ++side) {
            bool hit_leaf = side == 0 ? (hit_left && left_count > 0u) : (hit_right && right_count > 0u);
            if (!hit_leaf) continue;
            uint first = side == 0 ? left : right;
            uint count = side == 0 ? left_count : right_count;
            for (uint i = first; i < first + count; ++i) {
                float ti;
                float ui;
                float vi;
#if SDF_OBJECT_COUNT > 0
                bool hit = prim_kind(primitives[i]) == PRIM_SDF
                               ? !sdf_skip_objects &&
                                     sdf_intersect_primitive(primitives[i], origin, dir, t, ti, ui, vi)
                               : intersect_primitive(primitives[i], origin, dir, t, ti, ui, vi);
#else
                bool hit = intersect_primitive(primitives[i], origin, dir, t, ti, ui, vi);
#endif
#if SCENE_ALPHA_TESTED
                if (hit && prim_alpha_tested(primitives[i]))
                    hit = alpha_passes(primitives[i], ui, vi, dir);
#endif
                if (hit) {
                    t = ti;
                    u = ui;
                    v = vi;
                    prim_index = i;
                    if (any_hit) return true;
                }
            }
        }
        hit_left = hit_left && left_count == 0u && left != INVALID_ID && t_left <= t;
        hit_right = hit_right && right_count == 0u && right != INVALID_ID && t_right <= t;
        if (hit_left && hit_right) {
            uint near_child = t_left <= t_right ? left : right;
            uint far_child = t_left <= t_right ? right : left;
            stack[sp] = far_child;
            sp += 1u;
            node_index = near_child;
        } else if (hit_left) {
            node_index = left;
        } else if (hit_right) {
            node_index = right;
        } else {
            if (sp == 0u) break;
            sp -= 1u;
            node_index = stack[sp];
        }
    }
    return prim_index != INVALID_ID;
}

// Both modes in one call (what kernels/trace_rays_body.glsl uses).
bool bvh_trace(vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
               out uint prim_index, out float u, out float v) {
    return bvh2_traverse(origin, dir, t_max, any_hit, t, prim_index, u, v);
}

bool trace_closest(vec3 origin, vec3 dir, float t_max, out float t, out uint prim_index,
                   out float u, out float v) {
    return bvh2_traverse(origin, dir, t_max, false, t, prim_index, u, v);
}

bool trace_occluded(vec3 origin, vec3 dir, float t_max) {
    float t;
    uint prim_index;
    float u;
    float v;
    return bvh2_traverse(origin, dir, t_max, true, t, prim_index, u, v);
}
