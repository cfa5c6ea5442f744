// Tessellation of bicubic Bezier patches (the notes' P(s,t) = sum_i sum_j b_i(s) b_j(t) P_ij),
// shared by the GPU kernel (kernels/bezier_tessellate.comp) and the C++ tessellator
// (engine/geometry/bezier_tessellation.cpp): both call these functions, so they produce the
// same triangles.
//
// A patch is cut as the notes' tessellation shaders cut one: every edge has its own number
// of segments (an "outer level"), chosen from that edge's four control points alone, and the
// inside is a grid of segments_u × segments_v (the "inner levels"). The grid's interior
// vertices are joined to each edge's vertices by a strip (a zipper over the two sorted
// parameter lists). Two patches that share an edge therefore cut it the same way, and its
// vertices are evaluated from the four edge points alone, in a canonical order
// (tess_edge_reversed), with the Bernstein form that is exact at the ends: the two copies
// of a shared edge vertex are bitwise equal and the surface has no cracks.
//
// Control points of a patch: cp[4 * j + i] is P_ij, i along u (the patch's first
// parameter), j along v. Edge k of a patch: 0: v = 0, 1: u = 1, 2: v = 1, 3: u = 0; each
// edge's points in increasing parameter order.
//
// Vertices of a patch, local numbering: first the (Mu-1)(Mv-1) interior grid vertices
// (i = 1..Mu-1 fastest, j = 1..Mv-1), then for each edge its E_k + 1 vertices from
// parameter 0 to 1 (a patch's corner appears once on each of its two edges). Triangles:
// first two per interior grid quad, then each edge's strip: E_k + n_k triangles (n_k the
// interior segments along that side, Mu - 2 or Mv - 2), one fewer when the edge is
// collapsed to a point (the teapot's lid and bottom centres), whose zero-area triangle is
// left out. Every triangle winds counter-clockwise in (u, v), so its normal follows
// dP/du × dP/dv.
#ifndef LANTERN_SHARED_BEZIER_PATCH_H
#define LANTERN_SHARED_BEZIER_PATCH_H
#include "shared/math/bezier.h"

#define TESS_GROUP_SIZE 64
// Bindings of kernels/bezier_tessellate.comp.
#define TESS_BINDING_PATCHES 0   // GpuTessPatch per patch
#define TESS_BINDING_CONTROL 1   // vec4 control points, 16 per patch
#define TESS_BINDING_VERTICES 2  // GpuTessVertex per vertex
#define TESS_BINDING_INDICES 3   // uint, three per triangle
#define TESS_BINDING_COUNT 4
// What a dispatch of the kernel writes (TessParams::mode).
#define TESS_MODE_VERTICES 0u
#define TESS_MODE_QUADS 1u
#define TESS_MODE_STRIPS 2u

SHARED_BEGIN

// 48 bytes. How one patch is cut and where its output goes (offsets in the whole mesh).
struct GpuTessPatch {
    uint vertex_offset;   // first vertex
    uint triangle_offset; // first triangle
    uint quad_offset;     // first interior quad, over all patches (the quad dispatch's index)
    uint flags;           // bit k: edge k is collapsed to one point
    uint segments_u;      // Mu >= 2
    uint segments_v;      // Mv >= 2
    uint control_offset;  // first of its 16 control points
    uint pad0;
    uint edge_segments0; // E_k >= 1 for edge k
    uint edge_segments1;
    uint edge_segments2;
    uint edge_segments3;
};
STATIC_ASSERT_SIZE(GpuTessPatch, 48);

// 32 bytes: one tessellated vertex.
struct GpuTessVertex {
    vec4 position_u; // xyz: position; w: u
    vec4 normal_v;   // xyz: unit normal (dP/du × dP/dv); w: v
};
STATIC_ASSERT_SIZE(GpuTessVertex, 32);

// 16 bytes of push constants.
struct TessParams {
    uint mode;  // TESS_MODE_*
    uint begin; // first item of this dispatch
    uint count; // items in it
    uint patch_count;
};
STATIC_ASSERT_SIZE(TessParams, 16);

INLINE uint tess_edge_segments(GpuTessPatch p, uint k) {
    if (k == 0u) return p.edge_segments0;
    if (k == 1u) return p.edge_segments1;
    if (k == 2u) return p.edge_segments2;
    return p.edge_segments3;
}

// Interior segments along edge k's side: the grid's vertices next to the edge number n + 1.
INLINE uint tess_edge_inner_segments(GpuTessPatch p, uint k) {
    return ((k & 1u) == 0u ? p.segments_u : p.segments_v) - 2u;
}

INLINE uint tess_edge_collapsed(GpuTessPatch p, uint k) { return (p.flags >> k) & 1u; }

INLINE uint tess_interior_vertex_count(GpuTessPatch p) {
    return (p.segments_u - 1u) * (p.segments_v - 1u);
}

INLINE uint tess_quad_count(GpuTessPatch p) {
    return (p.segments_u - 2u) * (p.segments_v - 2u);
}

INLINE uint tess_strip_triangle_count(GpuTessPatch p, uint k) {
    return tess_edge_segments(p, k) + tess_edge_inner_segments(p, k) - tess_edge_collapsed(p, k);
}

INLINE uint tess_vertex_count(GpuTessPatch p) {
    uint n = tess_interior_vertex_count(p);
    for (uint k = 0u; k < 4u; ++k)
        n += tess_edge_segments(p, k) + 1u;
    return n;
}

INLINE uint tess_triangle_count(GpuTessPatch p) {
    uint n = 2u * tess_quad_count(p);
    for (uint k = 0u; k < 4u; ++k)
        n += tess_strip_triangle_count(p, k);
    return n;
}

// Index, within the patch's 16, of edge k's point m (in increasing parameter order).
INLINE uint tess_edge_control_index(uint k, uint m) {
    if (k == 0u) return m;           // v = 0: P_m0
    if (k == 1u) return 4u * m + 3u; // u = 1: P_3m
    if (k == 2u) return 12u + m;     // v = 1: P_m3
    return 4u * m;                   // u = 0: P_0m
}

// Whether a < b in the lexicographic order of (x, y, z).
INLINE bool tess_point_less(vec3 a, vec3 b) {
    if (a.x != b.x) return a.x < b.x;
    if (a.y != b.y) return a.y < b.y;
    return a.z < b.z;
}

// Whether an edge's canonical order is the reverse of p0..p3: the canonical order starts at
// the lesser end (lexicographically), or, when the ends coincide, at the lesser inner point.
// Both patches of a shared edge see the same four points, one set reversed, and so agree on
// the canonical order.
INLINE bool tess_edge_reversed(vec3 p0, vec3 p1, vec3 p2, vec3 p3) {
    if (p0 != p3) return tess_point_less(p3, p0);
    return tess_point_less(p2, p1);
}

// Point m of 0..segments along the edge p0..p3, evaluated in canonical order.
INLINE vec3 tess_edge_point(vec3 p0, vec3 p1, vec3 p2, vec3 p3, uint m, uint segments) {
    if (tess_edge_reversed(p0, p1, p2, p3))
        return bezier_point(p3, p2, p1, p0, float(segments - m) / float(segments));
    return bezier_point(p0, p1, p2, p3, float(m) / float(segments));
}

// P(u, v) and its partial derivatives.
INLINE vec3 patch_point(vec3 cp[16], float u, float v, OUT(vec3) du, OUT(vec3) dv) {
    vec4 bu = bernstein3(u);
    vec4 bv = bernstein3(v);
    vec4 dbu = bernstein3_derivative(u);
    vec4 dbv = bernstein3_derivative(v);
    vec3 p = vec3(0.0f);
    du = vec3(0.0f);
    dv = vec3(0.0f);
    for (uint j = 0u; j < 4u; ++j) {
        for (uint i = 0u; i < 4u; ++i) {
            vec3 c = cp[4u * j + i];
            p += (bu[i] * bv[j]) * c;
            du += (dbu[i] * bv[j]) * c;
            dv += (bu[i] * dbv[j]) * c;
        }
    }
    return p;
}

// The unit normal dP/du × dP/dv at (u, v). Where it vanishes (a collapsed edge: every
// dP/du there is 0) it is taken a little way towards the patch's centre, where the surface
// is regular; (0, 0, 1) if the patch is degenerate there too.
INLINE vec3 patch_normal(vec3 cp[16], float u, float v) {
    vec3 du;
    vec3 dv;
    for (uint attempt = 0u; attempt < 3u; ++attempt) {
        patch_point(cp, u, v, du, dv);
        vec3 n = cross(du, dv);
        float scale = dot(du, du) + dot(dv, dv);
        if (dot(n, n) > 1e-12f * scale * scale && scale > 0.0f) return normalize(n);
        u = mix(u, 0.5f, 1e-3f * float(attempt + 1u) * float(attempt + 1u));
        v = mix(v, 0.5f, 1e-3f * float(attempt + 1u) * float(attempt + 1u));
    }
    return vec3(0.0f, 0.0f, 1.0f);
}

// (u, v) of local vertex `id` of patch p; `edge` is set to the edge it lies on (4 for an
// interior vertex) and `m` to its index along that edge.
INLINE vec2 tess_vertex_uv(GpuTessPatch p, uint id, OUT(uint) edge, OUT(uint) m) {
    uint interior = tess_interior_vertex_count(p);
    if (id < interior) {
        edge = 4u;
        m = 0u;
        uint i = 1u + id % (p.segments_u - 1u);
        uint j = 1u + id / (p.segments_u - 1u);
        return vec2(float(i) / float(p.segments_u), float(j) / float(p.segments_v));
    }
    id -= interior;
    edge = 0u;
    for (uint k = 0u; k < 3u; ++k) {
        uint n = tess_edge_segments(p, k) + 1u;
        if (id < n) break;
        id -= n;
        edge = k + 1u;
    }
    m = id;
    float s = float(id) / float(tess_edge_segments(p, edge));
    if (edge == 0u) return vec2(s, 0.0f);
    if (edge == 1u) return vec2(1.0f, s);
    if (edge == 2u) return vec2(s, 1.0f);
    return vec2(0.0f, s);
}

INLINE vec2 tess_uv_of(GpuTessPatch p, uint id) {
    uint edge;
    uint m;
    return tess_vertex_uv(p, id, edge, m);
}

// Local vertex `id` of patch p over its control points: position, normal and (u, v).
INLINE GpuTessVertex tess_vertex(GpuTessPatch p, vec3 cp[16], uint id) {
    uint edge;
    uint m;
    vec2 uv = tess_vertex_uv(p, id, edge, m);
    vec3 position;
    if (edge < 4u) {
        position = tess_edge_point(cp[tess_edge_control_index(edge, 0u)],
                                   cp[tess_edge_control_index(edge, 1u)],
                                   cp[tess_edge_control_index(edge, 2u)],
                                   cp[tess_edge_control_index(edge, 3u)], m,
                                   tess_edge_segments(p, edge));
    } else {
        vec3 du;
        vec3 dv;
        position = patch_point(cp, uv.x, uv.y, du, dv);
    }
    GpuTessVertex out_vertex;
    out_vertex.position_u = vec4(position, uv.x);
    out_vertex.normal_v = vec4(patch_normal(cp, uv.x, uv.y), uv.y);
    return out_vertex;
}

// Local id of interior grid vertex (i, j), 1 <= i <= Mu-1, 1 <= j <= Mv-1.
INLINE uint tess_interior_id(GpuTessPatch p, uint i, uint j) {
    return (j - 1u) * (p.segments_u - 1u) + (i - 1u);
}

// Local id of edge k's vertex m.
INLINE uint tess_edge_vertex_id(GpuTessPatch p, uint k, uint m) {
    uint id = tess_interior_vertex_count(p);
    for (uint e = 0u; e < k; ++e)
        id += tess_edge_segments(p, e) + 1u;
    return id + m;
}

// Local id of the interior vertex m (0..n_k) next to edge k, in the edge's parameter order.
INLINE uint tess_edge_neighbour_id(GpuTessPatch p, uint k, uint m) {
    if (k == 0u) return tess_interior_id(p, 1u + m, 1u);
    if (k == 1u) return tess_interior_id(p, p.segments_u - 1u, 1u + m);
    if (k == 2u) return tess_interior_id(p, 1u + m, p.segments_v - 1u);
    return tess_interior_id(p, 1u, 1u + m);
}

// The triangle (a, b, c), turned so that it winds counter-clockwise in (u, v).
INLINE uvec3 tess_ccw(GpuTessPatch p, uint a, uint b, uint c) {
    vec2 ua = tess_uv_of(p, a);
    vec2 ub = tess_uv_of(p, b);
    vec2 uc = tess_uv_of(p, c);
    float area = (ub.x - ua.x) * (uc.y - ua.y) - (ub.y - ua.y) * (uc.x - ua.x);
    if (area < 0.0f) return uvec3(a, c, b);
    return uvec3(a, b, c);
}

// The two triangles of interior grid quad q of patch p (local vertex ids); `second` picks.
INLINE uvec3 tess_quad_triangle(GpuTessPatch p, uint q, bool second) {
    uint i = 1u + q % (p.segments_u - 2u);
    uint j = 1u + q / (p.segments_u - 2u);
    uint a = tess_interior_id(p, i, j);
    uint b = tess_interior_id(p, i + 1u, j);
    uint c = tess_interior_id(p, i + 1u, j + 1u);
    uint d = tess_interior_id(p, i, j + 1u);
    if (second) return uvec3(a, c, d);
    return uvec3(a, b, c);
}

// Edge k's strip is the zipper between the edge's E + 1 vertices (parameters a / E) and the
// grid's n + 1 vertices beside it (parameters (b + 1) / M, M = n + 2): a merge of the two
// sorted lists of "advance" events, the edge's a-th at (a + 1) / E and the grid's b-th at
// (b + 2) / M, ties going to the edge. Each event is one triangle. The merge position of the
// edge's a-th event is a plus the grid events strictly before it, so any step of the walk
// is found without walking it.
INLINE uint tess_edge_event_position(uint a, uint e, uint n) {
    int before = int(((a + 1u) * (n + 2u) + e - 1u) / e) - 2;
    return a + uint(clamp(before, 0, int(n)));
}

// Step t of edge k's strip (0 <= t < E_k + n_k), as local vertex ids; `degenerate` is set
// for the one zero-area triangle of a collapsed edge (step tess_edge_event_position(0)).
INLINE uvec3 tess_strip_step(GpuTessPatch p, uint k, uint t, OUT(bool) degenerate) {
    uint e = tess_edge_segments(p, k);
    uint n = tess_edge_inner_segments(p, k);
    // a: the edge events before step t (the first a whose position is t or later).
    uint lo = 0u;
    uint hi = e;
    while (lo < hi) {
        uint mid = (lo + hi) / 2u;
        if (tess_edge_event_position(mid, e, n) < t)
            lo = mid + 1u;
        else
            hi = mid;
    }
    uint a = lo;
    uint b = t - a;
    bool along_edge = a < e && tess_edge_event_position(a, e, n) == t;
    uint ea = tess_edge_vertex_id(p, k, a);
    uint ib = tess_edge_neighbour_id(p, k, b);
    degenerate = along_edge && tess_edge_collapsed(p, k) != 0u;
    if (along_edge) return tess_ccw(p, ea, tess_edge_vertex_id(p, k, a + 1u), ib);
    return tess_ccw(p, ea, tess_edge_neighbour_id(p, k, b + 1u), ib);
}

// The triangle slot, within the patch's strips' run for edge k, of step t: the collapsed
// edge's degenerate step has none, so the steps after it move down one.
INLINE uint tess_strip_slot(GpuTessPatch p, uint k, uint t) {
    if (tess_edge_collapsed(p, k) != 0u &&
        t > tess_edge_event_position(0u, tess_edge_segments(p, k), tess_edge_inner_segments(p, k)))
        return t - 1u;
    return t;
}

// The first triangle, within the patch, of edge k's strip.
INLINE uint tess_strip_first_triangle(GpuTessPatch p, uint k) {
    uint first = 2u * tess_quad_count(p);
    for (uint e = 0u; e < k; ++e)
        first += tess_strip_triangle_count(p, e);
    return first;
}

SHARED_END

#endif
