// Traversal of the bvh8q layout (shared/bvh_node.h GpuWideNode), in closest-hit and any-hit
// modes, and the two queries the integrators call: trace_closest and trace_occluded.
// Expects arrays `wide_nodes` and `primitives`. Written in the shared dialect (INLINE, OUT,
// no swizzles) so that a C++ context can include it too (the CPU tests of the layout).
//
// The walk keeps two groups, after Ylitie et al.: a node group (the first child index of a
// visited node and a mask of its inner children still to visit, in octant order, bits
// 24..31, with the node's inner-slot mask in bits 0..7) and a primitive group (a first
// primitive and a mask of the primitives still to test, bits 0..23). Each pass of the loop
// visits at most one node and tests at most one primitive; on a CPU-hosted Vulkan every
// branch of a loop body runs for all lanes anyway, so doing both in one pass keeps the lanes
// busy. Node groups with children left go on a stack of (first child, mask) pairs.
//
// Slab test per child: t = q * (scale / d) + (origin - o) / d with the near and far planes
// chosen per axis by the ray's direction signs once per node; the far distance is widened
// by 2 ulp as in shared/intersect.h intersect_box.
#include "shared/bvh_node.h"
#include "shared/intersect.h"

// Byte `slot` of the pair (lo: slots 0..3, hi: slots 4..7), as a float.
INLINE float bvh8q_byte(uint lo, uint hi, uint slot) {
    uint w = slot < 4u ? lo : hi;
    return float((w >> (8u * (slot & 3u))) & 0xffu);
}

INLINE float bvh8q_scale(uint e) { return uintBitsToFloat(e << 23u); }

// Hit mask of one node against the ray (bits as in the file comment, before masking).
INLINE uint bvh8q_intersect_node(GpuWideNode n, vec3 origin, vec3 inv_dir, uint inv_oct,
                                 float t_max) {
    vec3 p = vec3(n.origin_exp);
    uint ew = floatBitsToUint(n.origin_exp.w);
    vec3 scale = vec3(bvh8q_scale(ew & 0xffu), bvh8q_scale((ew >> 8u) & 0xffu),
                      bvh8q_scale((ew >> 16u) & 0xffu));
    uint imask = ew >> 24u;
    vec3 adj_inv = scale * inv_dir;
    vec3 adj_org = (p - origin) * inv_dir;
    // Near and far planes per axis: for a positive direction the low plane is near.
    bool px = inv_dir.x >= 0.0f;
    bool py = inv_dir.y >= 0.0f;
    bool pz = inv_dir.z >= 0.0f;
    uint near_x0 = px ? n.q_lo_xy.x : n.q_lo_z_hi_x.z;
    uint near_x1 = px ? n.q_lo_xy.y : n.q_lo_z_hi_x.w;
    uint far_x0 = px ? n.q_lo_z_hi_x.z : n.q_lo_xy.x;
    uint far_x1 = px ? n.q_lo_z_hi_x.w : n.q_lo_xy.y;
    uint near_y0 = py ? n.q_lo_xy.z : n.q_hi_yz.x;
    uint near_y1 = py ? n.q_lo_xy.w : n.q_hi_yz.y;
    uint far_y0 = py ? n.q_hi_yz.x : n.q_lo_xy.z;
    uint far_y1 = py ? n.q_hi_yz.y : n.q_lo_xy.w;
    uint near_z0 = pz ? n.q_lo_z_hi_x.x : n.q_hi_yz.z;
    uint near_z1 = pz ? n.q_lo_z_hi_x.y : n.q_hi_yz.w;
    uint far_z0 = pz ? n.q_hi_yz.z : n.q_lo_z_hi_x.x;
    uint far_z1 = pz ? n.q_hi_yz.w : n.q_lo_z_hi_x.y;
    uint hits = 0u;
    for (uint s = 0u; s < 8u; ++s) {
        float tnx = bvh8q_byte(near_x0, near_x1, s) * adj_inv.x + adj_org.x;
        float tny = bvh8q_byte(near_y0, near_y1, s) * adj_inv.y + adj_org.y;
        float tnz = bvh8q_byte(near_z0, near_z1, s) * adj_inv.z + adj_org.z;
        float tfx = bvh8q_byte(far_x0, far_x1, s) * adj_inv.x + adj_org.x;
        float tfy = bvh8q_byte(far_y0, far_y1, s) * adj_inv.y + adj_org.y;
        float tfz = bvh8q_byte(far_z0, far_z1, s) * adj_inv.z + adj_org.z;
        float enter = max(max(tnx, tny), max(tnz, 0.0f));
        float leave = min(min(tfx, tfy), min(tfz, t_max)) * 1.00000024f;
        uint meta = ((s < 4u ? n.index.z : n.index.w) >> (8u * (s & 3u))) & 0xffu;
        bool inner = ((imask >> s) & 1u) != 0u;
        uint bits = inner ? (1u << (WIDE_INNER_BIT + (s ^ inv_oct))) : ((meta >> 5u) << (meta & 31u));
        hits |= enter <= leave ? bits : 0u;
    }
    return hits;
}

// Returns whether anything was hit in (0, t_max); `prim_index` indexes `primitives`.
INLINE bool bvh8q_traverse(vec3 origin, vec3 dir, float t_max, bool any_hit, OUT(float) t,
                           OUT(uint) prim_index, OUT(float) u, OUT(float) v) {
    vec3 inv_dir = safe_inverse(dir);
    // Slot s is met at octant position s ^ inv_oct; position 7 (met first) is slot o, the
    // slot of the ray's octant o (bit k set when the direction's component k is negative).
    uint inv_oct = (dir.x >= 0.0f ? 1u : 0u) | (dir.y >= 0.0f ? 2u : 0u) |
                   (dir.z >= 0.0f ? 4u : 0u);
    uint stack_base[BVH_STACK_SIZE];
    uint stack_bits[BVH_STACK_SIZE];
    uint sp = 0u;
    // The root as the only pending child of a virtual group: position 7, slot 7 ^ inv_oct,
    // and an inner-slot mask with no bit below that slot, so its index is base + 0.
    uint group_base = 0u;
    uint group_bits = (1u << 31u) | (1u << (7u ^ inv_oct));
    uint prim_base = 0u;
    uint prim_bits = 0u;
    t = t_max;
    prim_index = INVALID_ID;
    u = 0.0f;
    v = 0.0f;
    while (true) {
        if (prim_bits == 0u && (group_bits & 0xff000000u) == 0u) {
            if (sp == 0u) break;
            sp -= 1u;
            group_base = stack_base[sp];
            group_bits = stack_bits[sp];
        }
        if (prim_bits == 0u) {
            uint pos = uint(findMSB(group_bits));
            group_bits &= ~(1u << pos);
            uint slot = (pos - WIDE_INNER_BIT) ^ inv_oct;
            uint below = group_bits & ((1u << slot) - 1u) & 0xffu;
            uint child = group_base + uint(bitCount(below));
            if ((group_bits & 0xff000000u) != 0u) {
                stack_base[sp] = group_base;
                stack_bits[sp] = group_bits;
                sp += 1u;
            }
            GpuWideNode n = wide_nodes[child];
            uint hits = bvh8q_intersect_node(n, origin, inv_dir, inv_oct, t);
            group_base = n.index.x;
            group_bits = (hits & 0xff000000u) | (floatBitsToUint(n.origin_exp.w) >> 24u);
            prim_base = n.index.y;
            prim_bits = hits & 0x00ffffffu;
        }
        if (prim_bits != 0u) {
            uint k = uint(findLSB(prim_bits));
            prim_bits &= prim_bits - 1u;
            float ti;
            float ui;
            float vi;
            if (intersect_primitive(primitives[prim_base + k], origin, dir, t, ti, ui, vi)) {
                t = ti;
                u = ui;
                v = vi;
                prim_index = prim_base + k;
                if (any_hit) return true;
            }
        }
    }
    return prim_index != INVALID_ID;
}

INLINE bool trace_closest(vec3 origin, vec3 dir, float t_max, OUT(float) t, OUT(uint) prim_index,
                          OUT(float) u, OUT(float) v) {
    return bvh8q_traverse(origin, dir, t_max, false, t, prim_index, u, v);
}

INLINE bool trace_occluded(vec3 origin, vec3 dir, float t_max) {
    float t;
    uint prim_index;
    float u;
    float v;
    return bvh8q_traverse(origin, dir, t_max, true, t, prim_index, u, v);
}
