// The bvh8q walk (common/bvh8q_traverse.glsl has the method), included once per level of
// the BVH it walks: the includer defines BVH8Q_WALK, the function's name, and BVH8Q_TEST, the
// test of one leaf primitive,
//   bool BVH8Q_TEST(uvec2 bases, uint index, Bvh8qShear shear, vec3 origin, vec3 dir,
//                   float t_max, bool any_hit, OUT(float) t, OUT(float) u, OUT(float) v,
//                   OUT(uint) hit_index, OUT(uint) hit_instance);
// No include guard: each level includes it.

// Returns whether anything was hit in (0, t_max) below node `root`; `prim_index` indexes
// `primitives` (the primitive hit, inside an instance too), `instance` is the global id of the
// instance it was hit in (INVALID_ID: none).
INLINE bool BVH8Q_WALK(uvec2 bases, uint root, vec3 origin, vec3 dir, float t_max, bool any_hit,
                       OUT(float) t, OUT(uint) prim_index, OUT(float) u, OUT(float) v,
                       OUT(uint) instance) {
    vec3 inv_dir = safe_inverse(dir);
    Bvh8qShear shear = bvh8q_shear(dir);
    // Slot s is met at octant position s ^ inv_oct; position 7 (met first) is slot o, the
    // slot of the ray's octant o (bit k set when the direction's component k is negative).
    uint inv_oct = (dir.x >= 0.0f ? 1u : 0u) | (dir.y >= 0.0f ? 2u : 0u) |
                   (dir.z >= 0.0f ? 4u : 0u);
    BVH8Q_DECLARE(0) BVH8Q_DECLARE(1) BVH8Q_DECLARE(2) BVH8Q_DECLARE(3)
    BVH8Q_DECLARE(4) BVH8Q_DECLARE(5) BVH8Q_DECLARE(6) BVH8Q_DECLARE(7)
    uint spill_base[BVH_STACK_SIZE];
    uint spill_bits[BVH_STACK_SIZE];
    uint depth = 0u; // entries on the whole stack (registers, then spilled)
    // The root as the only pending child of a virtual group: position 7, slot 7 ^ inv_oct,
    // and an inner-slot mask with no bit below that slot, so its index is base + 0.
    uint group_base = root;
    uint group_bits = (1u << 31u) | (1u << (7u ^ inv_oct));
    // The primitive group being tested, and the next one (a visit may run one group ahead).
    uint prim_base = 0u;
    uint prim_bits = 0u;
    uint next_base = 0u;
    uint next_bits = 0u;
    t = t_max;
    prim_index = INVALID_ID;
    instance = INVALID_ID;
    u = 0.0f;
    v = 0.0f;
    while (true) {
        bool pop = (group_bits & 0xff000000u) == 0u && depth > 0u;
        group_base = pop ? sb0 : group_base;
        group_bits = pop ? sm0 : group_bits;
        BVH8Q_SHIFT(pop, 0, 1) BVH8Q_SHIFT(pop, 1, 2) BVH8Q_SHIFT(pop, 2, 3)
        BVH8Q_SHIFT(pop, 3, 4) BVH8Q_SHIFT(pop, 4, 5) BVH8Q_SHIFT(pop, 5, 6)
        BVH8Q_SHIFT(pop, 6, 7)
        if (pop && depth > BVH8Q_REGS) {
            sb7 = spill_base[depth - BVH8Q_REGS - 1u];
            sm7 = spill_bits[depth - BVH8Q_REGS - 1u];
        }
        depth = pop ? depth - 1u : depth;

        // Visit the next child of the node group, unless two primitive groups are pending.
        bool visit = next_bits == 0u && (group_bits & 0xff000000u) != 0u;
        // (Masked so that the shifts stay defined when there is nothing to visit.)
        uint pos = uint(findMSB(group_bits)) & 31u;
        uint rest = group_bits & ~(1u << pos);
        uint slot = ((pos - WIDE_INNER_BIT) ^ inv_oct) & 7u;
        uint child = group_base + uint(bitCount(rest & ((1u << slot) - 1u) & 0xffu));
        bool push = visit && (rest & 0xff000000u) != 0u;
        if (push && depth >= BVH8Q_REGS) {
            spill_base[depth - BVH8Q_REGS] = sb7;
            spill_bits[depth - BVH8Q_REGS] = sm7;
        }
        BVH8Q_SHIFT(push, 7, 6) BVH8Q_SHIFT(push, 6, 5) BVH8Q_SHIFT(push, 5, 4)
        BVH8Q_SHIFT(push, 4, 3) BVH8Q_SHIFT(push, 3, 2) BVH8Q_SHIFT(push, 2, 1)
        BVH8Q_SHIFT(push, 1, 0)
        sb0 = push ? group_base : sb0;
        sm0 = push ? rest : sm0;
        depth = push ? depth + 1u : depth;
        if (visit) {
            GpuWideNode n = bvh8q_load_node(bases, child);
            uint hits = bvh8q_intersect_node(n, origin, inv_dir, inv_oct, t);
            group_base = n.index.x;
            group_bits = (hits & 0xff000000u) | (floatBitsToUint(n.origin_exp.w) >> 24u);
            bool first = prim_bits == 0u;
            prim_base = first ? n.index.y : prim_base;
            prim_bits = first ? hits & 0x00ffffffu : prim_bits;
            next_base = first ? next_base : n.index.y;
            next_bits = first ? next_bits : hits & 0x00ffffffu;
        }

        // Test the next pending primitive.
        bool advance = prim_bits == 0u;
        prim_base = advance ? next_base : prim_base;
        prim_bits = advance ? next_bits : prim_bits;
        next_bits = advance ? 0u : next_bits;
        if (prim_bits != 0u) {
            uint k = uint(findLSB(prim_bits));
            prim_bits &= prim_bits - 1u;
            float ti;
            float ui;
            float vi;
            uint hi;
            uint ii;
            if (BVH8Q_TEST(bases, prim_base + k, shear, origin, dir, t, any_hit, ti, ui, vi, hi,
                           ii)) {
                t = ti;
                u = ui;
                v = vi;
                prim_index = hi;
                instance = ii;
                if (any_hit) return true;
            }
        }
        // Checked at the end, so that a ray never spends a pass finding out it is done (a
        // ray that misses the root takes one pass, not two).
        if ((group_bits & 0xff000000u) == 0u && depth == 0u && prim_bits == 0u && next_bits == 0u)
            break;
    }
    return prim_index != INVALID_ID;
}

