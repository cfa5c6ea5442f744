// The bvh2 walk (common/bvh2_traverse.glsl), included once per level of the BVH it walks:
// the includer defines BVH2_WALK, the function's name, and BVH2_TEST, the test of one leaf
// primitive,
//   bool BVH2_TEST(uint index, vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
//                  out float u, out float v, out uint hit_index, out uint hit_instance);
// No include guard: each level includes it.

// Returns whether anything was hit in (0, t_max) below node `root`; `prim_index` indexes
// `primitives` (the primitive hit, inside an instance too), `instance` is the global id of the
// instance it was hit in (INVALID_ID: none).
bool BVH2_WALK(uint root, vec3 origin, vec3 dir, float t_max, bool any_hit, out float t,
               out uint prim_index, out float u, out float v, out uint instance) {
    vec3 inv_dir = safe_inverse(dir);
    uint stack[BVH_STACK_SIZE];
    uint sp = 0u;
    uint node_index = root;
    t = t_max;
    prim_index = INVALID_ID;
    instance = INVALID_ID;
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
                uint hi;
                uint ii;
                bool hit = BVH2_TEST(i, origin, dir, t, any_hit, ti, ui, vi, hi, ii);
                if (hit) {
                    t = ti;
                    u = ui;
                    v = vi;
                    prim_index = hi;
                    instance = ii;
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

