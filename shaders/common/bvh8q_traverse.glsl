// Traversal of the bvh8q layout (shared/data/bvh_node.h GpuWideNode), in closest-hit and any-hit
// modes, and the two queries the integrators call: trace_closest and trace_occluded.
// Written in the shared dialect (INLINE, OUT, no swizzles) so that a C++ context can include
// it too (the CPU tests of the layout). The context provides the loaders
//   uvec2 bvh8q_bases();  GpuWideNode bvh8q_load_node(uvec2 bases, uint i);
//   GpuPrimitive bvh8q_load_prim(uvec2 bases, uint i);
// which in GLSL read the texel buffer `bvh_texels` of kernels/scene_bindings.glsl (texel 0:
// x = first node texel, y = first primitive texel; five texels a node, three a primitive).
//
// The walk keeps two groups, after Ylitie et al.: a node group (the first child index of a
// visited node and a mask of its inner children still to visit, in octant order, bits
// 24..31, with the node's inner-slot mask in bits 0..7) and a primitive group (a first
// primitive and a mask of the primitives still to test, bits 0..23). Each pass of the loop
// visits at most one node and tests at most one primitive; the visits may run one primitive
// group ahead of the tests, so that both halves of a pass are usually busy.
//
// Shaped for CPU Vulkan drivers (lavapipe), which run a subgroup as SIMD lanes and execute
// every branch of a loop body for all lanes: the body is one straight pass (a visit and a
// test side by side); the node groups still to visit are kept in eight registers shifted
// by selects, since indexed local arrays become per-lane memory loops there, and only
// deeper entries spill to a memory stack; nodes and primitives are read by texel fetches
// (vector gathers) instead of storage-buffer loads (per-lane loops). The triangle test is
// shared/math/intersect.h intersect_triangle with its per-ray half (axis permutation and shear)
// hoisted out of the loop and its permutation done by selects; it computes the same values.
//
// Slab test per child: t = q * (scale / d) + (origin - o) / d with the near and far planes
// chosen per axis by the ray's direction signs once per node; the far distance is widened
// by 2 ulp as in shared/math/intersect.h intersect_box.
#include "shared/data/bvh_node.h"
#include "shared/math/intersect.h"
#include "shared/data/scene_features.h"

#ifndef __cplusplus
INLINE uvec2 bvh8q_bases() {
    uvec4 header = texelFetch(bvh_texels, 0);
    return uvec2(header.x, header.y);
}

INLINE GpuWideNode bvh8q_load_node(uvec2 bases, uint i) {
    int b = int(bases.x + 5u * i);
    GpuWideNode n;
    n.origin_exp = uintBitsToFloat(texelFetch(bvh_texels, b));
    n.index = texelFetch(bvh_texels, b + 1);
    n.q_lo_xy = texelFetch(bvh_texels, b + 2);
    n.q_lo_z_hi_x = texelFetch(bvh_texels, b + 3);
    n.q_hi_yz = texelFetch(bvh_texels, b + 4);
    return n;
}

INLINE GpuPrimitive bvh8q_load_prim(uvec2 bases, uint i) {
    int b = int(bases.y + 3u * i);
    GpuPrimitive p;
    p.p0 = uintBitsToFloat(texelFetch(bvh_texels, b));
    p.p1 = uintBitsToFloat(texelFetch(bvh_texels, b + 1));
    p.p2 = uintBitsToFloat(texelFetch(bvh_texels, b + 2));
    return p;
}
#endif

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
        uint bits = inner ? (1u << (WIDE_INNER_BIT + (s ^ inv_oct)))
                          : ((meta >> 5u) << (meta & 31u));
        hits |= enter <= leave ? bits : 0u;
    }
    return hits;
}

// The per-ray half of intersect_triangle: the axis permutation (as select masks: k0 means
// axis 0, k1 axis 1, neither axis 2) and the shear.
struct Bvh8qShear {
    bool x0;
    bool x1;
    bool y0;
    bool y1;
    bool z0;
    bool z1;
    float sx;
    float sy;
    float sz;
};

INLINE float bvh8q_pick(vec3 v, bool k0, bool k1) { return k0 ? v.x : (k1 ? v.y : v.z); }

INLINE Bvh8qShear bvh8q_shear(vec3 dir) {
    uint kz = max_dimension(abs(dir));
    uint kx = (kz + 1u) % 3u;
    uint ky = (kx + 1u) % 3u;
    float dz = kz == 0u ? dir.x : (kz == 1u ? dir.y : dir.z);
    if (dz < 0.0f) {
        uint tmp = kx;
        kx = ky;
        ky = tmp;
    }
    Bvh8qShear r;
    r.x0 = kx == 0u;
    r.x1 = kx == 1u;
    r.y0 = ky == 0u;
    r.y1 = ky == 1u;
    r.z0 = kz == 0u;
    r.z1 = kz == 1u;
    r.sz = 1.0f / dz;
    r.sx = bvh8q_pick(dir, r.x0, r.x1) * r.sz;
    r.sy = bvh8q_pick(dir, r.y0, r.y1) * r.sz;
    return r;
}

// intersect_triangle's per-triangle half (same arithmetic, without early returns).
INLINE bool bvh8q_triangle(Bvh8qShear r, vec3 origin, vec3 v0, vec3 v1, vec3 v2, float t_max,
                           OUT(float) t, OUT(float) u, OUT(float) v) {
    vec3 a = v0 - origin;
    vec3 b = v1 - origin;
    vec3 c = v2 - origin;
    float az = bvh8q_pick(a, r.z0, r.z1);
    float bz = bvh8q_pick(b, r.z0, r.z1);
    float cz = bvh8q_pick(c, r.z0, r.z1);
    float ax = bvh8q_pick(a, r.x0, r.x1) - r.sx * az;
    float ay = bvh8q_pick(a, r.y0, r.y1) - r.sy * az;
    float bx = bvh8q_pick(b, r.x0, r.x1) - r.sx * bz;
    float by = bvh8q_pick(b, r.y0, r.y1) - r.sy * bz;
    float cx = bvh8q_pick(c, r.x0, r.x1) - r.sx * cz;
    float cy = bvh8q_pick(c, r.y0, r.y1) - r.sy * cz;
    float e0 = cx * by - cy * bx;
    float e1 = ax * cy - ay * cx;
    float e2 = bx * ay - by * ax;
    bool outside = (e0 < 0.0f || e1 < 0.0f || e2 < 0.0f) && (e0 > 0.0f || e1 > 0.0f || e2 > 0.0f);
    float det = e0 + e1 + e2;
    float inv_det = 1.0f / det;
    float tt = (e0 * (r.sz * az) + e1 * (r.sz * bz) + e2 * (r.sz * cz)) * inv_det;
    t = tt;
    u = e1 * inv_det;
    v = e2 * inv_det;
    return !outside && det != 0.0f && tt > 0.0f && tt < t_max;
}

// A kernel for scenes without spheres defines BVH8Q_TRIANGLES_ONLY: lavapipe would run the
// sphere test (a square root and a division) for every primitive otherwise.
// Triangle p, and its alpha test where the scene has cut-outs (a kernel compiled with
// SCENE_ALPHA_TESTED; the others pay nothing). Both BVH levels test triangles with it.
INLINE bool bvh8q_triangle_hit(GpuPrimitive p, Bvh8qShear shear, vec3 origin, vec3 dir,
                               float t_max, OUT(float) t, OUT(float) u, OUT(float) v) {
    bool hit = bvh8q_triangle(shear, origin, vec3(p.p0), vec3(p.p1), vec3(p.p2), t_max, t, u, v);
#if SCENE_ALPHA_TESTED
    if (hit && prim_alpha_tested(p)) hit = alpha_passes(p, u, v, dir);
#endif
    return hit;
}

INLINE bool bvh8q_primitive(GpuPrimitive p, Bvh8qShear shear, vec3 origin, vec3 dir, float t_max,
                            OUT(float) t, OUT(float) u, OUT(float) v) {
#ifndef BVH8Q_TRIANGLES_ONLY
#if SCENE_SPHERES
    if (prim_kind(p) == PRIM_SPHERE) {
        u = 0.0f;
        v = 0.0f;
        return intersect_sphere(origin, dir, vec3(p.p0), p.p1.x, t_max, t);
    }
#endif
#if SDF_OBJECT_COUNT > 0
    if (prim_kind(p) == PRIM_SDF)
        return !sdf_skip_objects && sdf_intersect_primitive(p, origin, dir, t_max, t, u, v);
#endif
#if SCENE_CSG
    if (prim_kind(p) == PRIM_CSG) return csg_intersect_primitive(p, origin, dir, t_max, t, u, v);
#endif
    if (prim_kind(p) != PRIM_TRIANGLE) return false; // SDF objects without their functions
#endif
    return bvh8q_triangle_hit(p, shear, origin, dir, t_max, t, u, v);
}

// Register stack of node groups: entry 0 is the top; `push` and `pop` shift all entries.
#define BVH8Q_REGS 8u
#define BVH8Q_DECLARE(i) uint sb##i = 0u; uint sm##i = 0u;
#define BVH8Q_SHIFT(c, i, j) sb##i = c ? sb##j : sb##i; sm##i = c ? sm##j : sm##i;

#if SCENE_INSTANCED
// Instances (two-level BVH, docs/architecture.md "Instances"): an instance's leaf holds the
// root of its mesh's BVH in p0.x; the walk goes on below it with the ray in the mesh's space
// (shared/integrators/instance.h), whose triangles the mesh level tests.
INLINE bool bvh8q_test_mesh(uvec2 bases, uint index, Bvh8qShear shear, vec3 origin, vec3 dir,
                            float t_max, bool any_hit, OUT(float) t, OUT(float) u, OUT(float) v,
                            OUT(uint) hit_index, OUT(uint) hit_instance) {
    hit_index = index;
    hit_instance = INVALID_ID;
    return bvh8q_triangle_hit(bvh8q_load_prim(bases, index), shear, origin, dir, t_max, t, u, v);
}
#define BVH8Q_WALK bvh8q_walk_mesh
#define BVH8Q_TEST bvh8q_test_mesh
#include "common/bvh8q_walk.glsl"
#undef BVH8Q_WALK
#undef BVH8Q_TEST
#endif

INLINE bool bvh8q_test_scene(uvec2 bases, uint index, Bvh8qShear shear, vec3 origin, vec3 dir,
                             float t_max, bool any_hit, OUT(float) t, OUT(float) u, OUT(float) v,
                             OUT(uint) hit_index, OUT(uint) hit_instance) {
    hit_index = index;
    hit_instance = INVALID_ID;
    GpuPrimitive p = bvh8q_load_prim(bases, index);
#if SCENE_INSTANCED
    if (prim_kind(p) == PRIM_INSTANCE) {
        uint gid = prim_global_id(p);
        uint mesh_instance;
        bool hit = bvh8q_walk_mesh(bases, floatBitsToUint(p.p0.x), instance_to_object(gid, origin),
                                   instance_vector_to_object(gid, dir), t_max, any_hit, t,
                                   hit_index, u, v, mesh_instance);
        hit_instance = gid;
        return hit;
    }
#endif
    return bvh8q_primitive(p, shear, origin, dir, t_max, t, u, v);
}
#define BVH8Q_WALK bvh8q_walk_scene
#define BVH8Q_TEST bvh8q_test_scene
#include "common/bvh8q_walk.glsl"
#undef BVH8Q_WALK
#undef BVH8Q_TEST

// Returns whether anything was hit in (0, t_max); `prim_index` indexes `primitives`, and
// `instance` is the global id of the instance hit (INVALID_ID: none).
INLINE bool bvh8q_traverse(vec3 origin, vec3 dir, float t_max, bool any_hit, OUT(float) t,
                           OUT(uint) prim_index, OUT(float) u, OUT(float) v, OUT(uint) instance) {
    return bvh8q_walk_scene(bvh8q_bases(), 0u, origin, dir, t_max, any_hit, t, prim_index, u, v,
                            instance);
}

// Both modes in one call (what kernels/trace_rays_body.glsl uses).
INLINE bool bvh_trace(vec3 origin, vec3 dir, float t_max, bool any_hit, OUT(float) t,
                      OUT(uint) prim_index, OUT(float) u, OUT(float) v, OUT(uint) instance) {
    return bvh8q_traverse(origin, dir, t_max, any_hit, t, prim_index, u, v, instance);
}

// The primitive a hit's `prim_index` names: the traversal's own texel copy, which is the only
// copy of the primitives bvh8q keeps on the device (the shading reads it too).
INLINE GpuPrimitive traced_primitive(uint prim_index) {
    return bvh8q_load_prim(bvh8q_bases(), prim_index);
}

#include "common/trace_queries.glsl"
