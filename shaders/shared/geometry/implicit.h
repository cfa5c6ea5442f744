// Implicit surfaces (the notes' Appendix D): control points whose force fields F_k drop off
// with distance, summed; the surface is where the sum equals a threshold T, "hot" inside
// (F >= T) and "cold" outside. The three fields of the notes, with a = strength and
// b = radius:
//   Blinn's blobby molecules  F(r) = a e^(-b' r²), here with b' = 1 / b² so that b is a length;
//   Blinn's metaballs         F(r) = a (1 - 3r²/b²) for r < b/3, (3a/2)(1 - r/b)² for r < b, else 0;
//   the Wyvills' soft objects F(r) = a (1 - 4r⁶/9b⁶ + 17r⁴/9b⁴ - 22r²/9b²) for r < b, else 0.
//
// Polygonised by the notes' octree: a cube around the surface is split level by level,
// keeping a cell only while the field's interval bound over it straddles T (each field
// falls with distance, so over a box it lies between its values at the box's farthest and
// nearest points: a cell that cannot hold surface is discarded, which the corner test alone
// would do too eagerly for blobs smaller than a cell). The leaves are cut by marching
// tetrahedra: every cube into six tetrahedra around its main diagonal, the same split in
// every cube, so neighbouring cubes cut their shared faces alike and the notes' ambiguous
// cases of the cube never arise. Edge vertices are the notes' improved ones, interpolated
// by the field, t = (T - F(P1)) / (F(P2) - F(P1)), computed from the edge's lower grid
// corner first so both cells at an edge make the same point; normals are the field's
// gradient, pointing from hot to cold.
//
// Included into a context (no include guard) that provides
//   vec4 implicit_ball(uint i)   ball i: xyz centre, w strength a
//   float implicit_radius(uint i) ball i's radius b
// GLSL: kernels/implicit_polygonise.comp (storage buffers); C++: the struct in
// engine/geometry/implicit_polygonise.cpp. A context that defines IMPLICIT_CONTEXT_FIELD
// provides the field itself instead: implicit_field, implicit_gradient and
// implicit_box_may_cross with the signatures below (the C++ polygonisation of SDF trees, and
// so of CSG shapes, engine/geometry/implicit_polygonise.cpp).

// implicit_ball_field (F_k and dF_k/d(r²)) is in shared/geometry/implicit_field.h.

#ifndef IMPLICIT_CONTEXT_FIELD
float implicit_field(ImplicitShape s, vec3 p) {
    float f = 0.0f;
    for (uint i = 0u; i < s.ball_count; ++i) {
        vec4 ball = implicit_ball(i);
        vec3 d = p - vec3(ball);
        f += implicit_ball_field(s.field, ball.w, implicit_radius(i), dot(d, d)).x;
    }
    return f;
}

vec3 implicit_gradient(ImplicitShape s, vec3 p) {
    vec3 g = vec3(0.0f);
    for (uint i = 0u; i < s.ball_count; ++i) {
        vec4 ball = implicit_ball(i);
        vec3 d = p - vec3(ball);
        g += (2.0f * implicit_ball_field(s.field, ball.w, implicit_radius(i), dot(d, d)).y) * d;
    }
    return g;
}

// Whether the field over the box [lo, hi] can reach T: its interval bound straddles it.
bool implicit_box_may_cross(ImplicitShape s, vec3 lo, vec3 hi) {
    float low = 0.0f;
    float high = 0.0f;
    for (uint i = 0u; i < s.ball_count; ++i) {
        vec4 ball = implicit_ball(i);
        vec3 c = vec3(ball);
        vec3 nearest = clamp(c, lo, hi) - c;
        vec3 farthest = max(abs(lo - c), abs(hi - c));
        float b = implicit_radius(i);
        high += implicit_ball_field(s.field, ball.w, b, dot(nearest, nearest)).x;
        low += implicit_ball_field(s.field, ball.w, b, dot(farthest, farthest)).x;
    }
    return low <= s.threshold && high >= s.threshold;
}
#endif

// The world position of grid point g (finest-level corners).
vec3 implicit_grid_point(ImplicitShape s, ivec3 g) {
    return vec3(s.origin) + vec3(g) * s.cell_size;
}

// A cell's corner k (bit 0: +x, bit 1: +y, bit 2: +z).
ivec3 implicit_corner(ivec3 cell, uint k) {
    return cell + ivec3(int(k & 1u), int((k >> 1u) & 1u), int((k >> 2u) & 1u));
}

// The six tetrahedra around the main diagonal, corner 0 to corner 7.
uvec4 implicit_tetrahedron(uint t) {
    if (t == 0u) return uvec4(0u, 7u, 1u, 3u);
    if (t == 1u) return uvec4(0u, 7u, 3u, 2u);
    if (t == 2u) return uvec4(0u, 7u, 2u, 6u);
    if (t == 3u) return uvec4(0u, 7u, 6u, 4u);
    if (t == 4u) return uvec4(0u, 7u, 4u, 5u);
    return uvec4(0u, 7u, 5u, 1u);
}

// Triangles tetrahedron t of a cell with these corner values makes: 0, 1 or 2.
uint implicit_tetra_triangle_count(float values[8], float threshold, uint t) {
    uvec4 c = implicit_tetrahedron(t);
    uint hot = 0u;
    for (uint k = 0u; k < 4u; ++k)
        if (values[c[k]] >= threshold) ++hot;
    if (hot == 0u || hot == 4u) return 0u;
    return hot == 2u ? 2u : 1u;
}

uint implicit_cell_triangle_count(float values[8], float threshold) {
    uint n = 0u;
    for (uint t = 0u; t < 6u; ++t) n += implicit_tetra_triangle_count(values, threshold, t);
    return n;
}

// The notes' improved edge vertex between grid points a and b (values fa, fb), from the
// lesser point: the same bits from either cell.
vec3 implicit_edge_point(ImplicitShape s, ivec3 a, float fa, ivec3 b, float fb) {
    bool swap = a.x > b.x || (a.x == b.x && (a.y > b.y || (a.y == b.y && a.z > b.z)));
    ivec3 lo = swap ? b : a;
    ivec3 hi = swap ? a : b;
    float flo = swap ? fb : fa;
    float fhi = swap ? fa : fb;
    float t = (s.threshold - flo) / (fhi - flo);
    vec3 plo = implicit_grid_point(s, lo);
    vec3 phi = implicit_grid_point(s, hi);
    return plo + t * (phi - plo);
}

GpuTessVertex implicit_vertex(ImplicitShape s, vec3 p) {
    vec3 g = implicit_gradient(s, p);
    float l = length(g);
    GpuTessVertex v;
    v.position_u = vec4(p, 0.0f);
    // The field falls outwards: the outward normal is -gradient.
    v.normal_v = vec4(l > 0.0f ? -g / l : vec3(0.0f, 0.0f, 1.0f), 0.0f);
    return v;
}

// Triangle `index` (0 .. implicit_cell_triangle_count - 1) of the cell: its corners, wound
// so that its normal points from the hot corners to the cold ones.
void implicit_cell_triangle(ImplicitShape s, ivec3 cell, float values[8], uint index,
                            OUT(vec3) p0, OUT(vec3) p1, OUT(vec3) p2) {
    uint t = 0u;
    uint k = index;
    for (; t < 6u; ++t) {
        uint n = implicit_tetra_triangle_count(values, s.threshold, t);
        if (k < n) break;
        k -= n;
    }
    uvec4 c = implicit_tetrahedron(t);
    // The tetrahedron's hot and cold corners.
    uint hot[4];
    uint cold[4];
    uint nh = 0u;
    uint nc = 0u;
    for (uint j = 0u; j < 4u; ++j) {
        if (values[c[j]] >= s.threshold)
            hot[nh++] = c[j];
        else
            cold[nc++] = c[j];
    }
    vec3 hot_centre = vec3(0.0f);
    vec3 cold_centre = vec3(0.0f);
    for (uint j = 0u; j < nh; ++j) hot_centre += implicit_grid_point(s, implicit_corner(cell, hot[j]));
    for (uint j = 0u; j < nc; ++j) cold_centre += implicit_grid_point(s, implicit_corner(cell, cold[j]));
    vec3 outward = cold_centre / float(nc) - hot_centre / float(nh);
    // Each crossed edge's point.
    #define IMPLICIT_EDGE(h, c) implicit_edge_point(s, implicit_corner(cell, h), values[h], implicit_corner(cell, c), values[c])
    if (nh == 1u || nc == 1u) {
        uint apex = nh == 1u ? hot[0] : cold[0];
        uint o0 = nh == 1u ? cold[0] : hot[0];
        uint o1 = nh == 1u ? cold[1] : hot[1];
        uint o2 = nh == 1u ? cold[2] : hot[2];
        p0 = IMPLICIT_EDGE(apex, o0);
        p1 = IMPLICIT_EDGE(apex, o1);
        p2 = IMPLICIT_EDGE(apex, o2);
    } else {
        // Two hot, two cold: the quad h0c0, h0c1, h1c1, h1c0, cut along h0c0–h1c1.
        vec3 q0 = IMPLICIT_EDGE(hot[0], cold[0]);
        vec3 q1 = IMPLICIT_EDGE(hot[0], cold[1]);
        vec3 q2 = IMPLICIT_EDGE(hot[1], cold[1]);
        vec3 q3 = IMPLICIT_EDGE(hot[1], cold[0]);
        p0 = q0;
        p1 = k == 0u ? q1 : q2;
        p2 = k == 0u ? q2 : q3;
    }
    #undef IMPLICIT_EDGE
    if (dot(cross(p1 - p0, p2 - p0), outward) < 0.0f) {
        vec3 tmp = p1;
        p1 = p2;
        p2 = tmp;
    }
}
