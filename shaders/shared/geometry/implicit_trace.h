// Implicit surfaces traced directly (the notes' Appendix D fields, "render": "trace";
// docs/patches.md): the first point along the ray where the summed field F crosses the
// threshold T, found by a root finder that an interval bound keeps from skipping any
// crossing wider than its leaf.
//
// The bound: along a segment [ta, tb] of the ray, each ball's squared distance to the ray
// is a quadratic in t, least at the clamped foot of the perpendicular from the centre and
// greatest at the segment end farther from it. Every field falls with distance
// (shared/geometry/implicit_field.h), so F over the segment lies between the sum of the
// balls' values at their farthest points and the sum at their nearest: exact per ball, and
// far tighter than a Lipschitz step near other balls. The segments are visited front to
// back, depth first (without a stack: a segment is its level and index): one whose bound
// excludes T holds no crossing and is dropped; one that
// may hold one is halved until it is no longer than the shape's leaf length (its world
// box's diagonal over IMPLICIT_TRACE_LEAVES). A leaf whose ends' fields lie on either side
// of T holds the hit, found by IMPLICIT_TRACE_BISECTIONS halvings; a leaf whose ends agree
// is taken to touch the surface without crossing it (a crossing pair closer together than a
// leaf is missed, as the polygoniser misses one within a cell). Rays that start inside the
// surface (F >= T) find where they leave it. The normal is the field's gradient turned
// outwards (-grad F, unit), as the polygoniser's.
//
// The shape is a PRIM_CSG primitive whose p2.z says CSG_SHAPE_IMPLICIT (shared/data/
// scene_data.h; engine/render/flat_scene.cpp writes it): p2.x its first record in shading[],
// p2.y the count (uint bits | CSG_BITS). The first record holds uv.x = T, uv.y = the leaf
// length, uv.z = the field (IMPLICIT_* | CSG_BITS, uint bits); then one record per ball:
// n0_u0 = (centre, strength a), n1_v0.x = radius b.
//
// Included INSIDE a kernel context (it reads shading[]) by shared/integrators/csg.h, in GLSL
// and in C++ (engine/cpu/embree_scene.cpp's user geometry). No include guard in C++.

// Halvings of a leaf that holds a crossing: 2^-16 of a leaf, below float spacing for any
// leaf of a box within 10^4 of the origin.
#define IMPLICIT_TRACE_BISECTIONS 16u
// Levels of halving at most: enough for a chord of the whole diagonal (2^13 leaves) and more
// for rounding.
#define IMPLICIT_TRACE_DEPTH 20u
// Segments visited per ray at most (a guard; a ray visits about 2 x 13 in the common case).
#define IMPLICIT_TRACE_VISITS 4096u

// Rounding: the bound's sums and a point's may differ in their last bits, so the bound
// drops a segment only when it misses T by more than this part of T (a leaf whose end lies
// within it is tested by its ends' signs instead).
#define IMPLICIT_TRACE_SLACK 1e-5f

// F at o + t d, each ball's offset written as the bound writes it ((o - c) + t d), so that a
// leaf's end has the same value in both leaves that share it.
INLINE float implicit_trace_field(uint first, uint count, uint field, vec3 o, vec3 d, float t) {
    float f = 0.0f;
    // Four balls per iteration: lavapipe counts loop iterations (engine/gpu/passes.h).
    for (uint i = 1u; i < count; i += 4u) {
        for (uint k = 0u; k < 4u; ++k) { // (a constant count, which the compilers unroll)
            if (i + k < count) {
                GpuTriangleShading r = shading[first + i + k];
                vec3 p = (o - vec3(r.n0_u0)) + t * d;
                f += implicit_ball_field(field, r.n0_u0.w, r.n1_v0.x, dot(p, p)).x;
            }
        }
    }
    return f;
}

INLINE vec3 implicit_trace_gradient(uint first, uint count, uint field, vec3 p) {
    vec3 g = vec3(0.0f);
    for (uint i = 1u; i < count; ++i) {
        GpuTriangleShading r = shading[first + i];
        vec3 d = p - vec3(r.n0_u0);
        g += (2.0f * implicit_ball_field(field, r.n0_u0.w, r.n1_v0.x, dot(d, d)).y) * d;
    }
    return g;
}

// Whether F over o + t d, t in [ta, tb], can reach T: its interval bound straddles T.
INLINE bool implicit_trace_may_cross(uint first, uint count, uint field, float threshold,
                                     vec3 o, vec3 d, float dd, float ta, float tb) {
    float low = 0.0f;
    float high = 0.0f;
    for (uint i = 1u; i < count; i += 4u) {
        for (uint k = 0u; k < 4u; ++k) {
            if (i + k < count) {
                GpuTriangleShading r = shading[first + i + k];
                vec3 oc = o - vec3(r.n0_u0);
                float foot = -dot(oc, d) / dd; // where the squared distance is least
                vec3 nearest = oc + clamp(foot, ta, tb) * d;
                vec3 farthest = oc + (foot - ta > tb - foot ? ta : tb) * d;
                high += implicit_ball_field(field, r.n0_u0.w, r.n1_v0.x, dot(nearest, nearest)).x;
                low += implicit_ball_field(field, r.n0_u0.w, r.n1_v0.x, dot(farthest, farthest)).x;
            }
        }
        if (low > threshold * (1.0f + IMPLICIT_TRACE_SLACK)) return false; // hot throughout already
    }
    return high >= threshold * (1.0f - IMPLICIT_TRACE_SLACK);
}

// The traversal's test of an implicit shape (t_lo, t_hi: the ray's span in its box): on a
// hit, t and the outward unit normal.
INLINE bool implicit_trace(GpuPrimitive prim, vec3 o, vec3 d, float t_lo, float t_hi,
                           OUT(float) t, OUT(vec3) normal) {
    uint first = floatBitsToUint(prim.p2.x) & ~CSG_BITS;
    uint count = floatBitsToUint(prim.p2.y) & ~CSG_BITS;
    GpuTriangleShading head = shading[first];
    float threshold = head.uv.x;
    float leaf = head.uv.y;
    uint field = floatBitsToUint(head.uv.z) & ~CSG_BITS;
    float dd = dot(d, d);
    if (!(dd > 0.0f)) return false;
    float leaf_t = leaf / sqrt(dd); // the leaf length in t
    float span = t_hi - t_lo;
    // The segment is index / 2^level .. (index + 1) / 2^level of [t_lo, t_hi]: the walk needs no
    // stack, and the end two leaves share is the same float from both, as index / 2^level is
    // exact.
    uint level = 0u;
    uint index = 0u;
    for (uint visit = 0u; visit < IMPLICIT_TRACE_VISITS; ++visit) {
        float scale = 1.0f / float(1u << level);
        float ta = t_lo + span * (float(index) * scale);
        float tb = t_lo + span * (float(index + 1u) * scale);
        if (implicit_trace_may_cross(first, count, field, threshold, o, d, dd, ta, tb)) {
            if (tb - ta > leaf_t && level + 1u < IMPLICIT_TRACE_DEPTH) {
                // The near half first.
                ++level;
                index *= 2u;
                continue;
            }
            bool hot_a = implicit_trace_field(first, count, field, o, d, ta) >= threshold;
            bool hot_b = implicit_trace_field(first, count, field, o, d, tb) >= threshold;
            if (hot_a != hot_b) {
                float a = ta;
                float b = tb;
                for (uint k = 0u; k < IMPLICIT_TRACE_BISECTIONS; ++k) {
                    float m = 0.5f * (a + b);
                    bool hot_m = implicit_trace_field(first, count, field, o, d, m) >= threshold;
                    if (hot_m == hot_a)
                        a = m;
                    else
                        b = m;
                }
                t = 0.5f * (a + b);
                vec3 g = implicit_trace_gradient(first, count, field, o + t * d);
                float len = length(g);
                normal = len > 0.0f ? -g / len : -d / sqrt(dd);
                return true;
            }
        }
        // The next segment along the ray: up past the far halves finished, then across.
        while ((index & 1u) != 0u) {
            index >>= 1u;
            --level;
        }
        if (level == 0u) return false;
        ++index;
    }
    return false;
}
