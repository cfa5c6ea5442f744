// Signed distances of the SDF primitives, in each primitive's own frame (the tree's
// transforms move the point, never the primitive). All are exact except the ellipsoid,
// which is a bound that never over-estimates. Compiled as GLSL (the generated scene
// functions call them) and as C++ (the CPU evaluator of engine/sdf calls the same code).
#ifndef LANTERN_SHARED_SDF_PRIMITIVES_H
#define LANTERN_SHARED_SDF_PRIMITIVES_H
#include "shared/math/prelude.h"

SHARED_BEGIN

// The notes' sphere: distance to the centre minus the radius.
INLINE float sdf_sphere(vec3 p, float radius) {
    return length(p) - radius;
}

// The notes' cube with half-extents b: outside, the distance to the nearest point of the
// box; inside, minus the distance to the nearest face.
INLINE float sdf_box(vec3 p, vec3 b) {
    vec3 d = abs(p) - b;
    return min(max(d.x, max(d.y, d.z)), 0.0f) + length(max(d, vec3(0.0f)));
}

// A box of half-extents b whose edges are rounded with radius r (r <= min(b)).
INLINE float sdf_rounded_box(vec3 p, vec3 b, float r) {
    return sdf_box(p, b - vec3(r)) - r;
}

// Infinite cylinder about the y axis.
INLINE float sdf_cylinder(vec3 p, float radius) {
    return length(vec2(p.x, p.z)) - radius;
}

// Cylinder about the y axis from y = -half_height to +half_height: the 2D box distance in
// the (radial, axial) half-plane.
INLINE float sdf_capped_cylinder(vec3 p, float radius, float half_height) {
    vec2 d = abs(vec2(length(vec2(p.x, p.z)), p.y)) - vec2(radius, half_height);
    return min(max(d.x, d.y), 0.0f) + length(max(d, vec2(0.0f)));
}

// Torus in the xz plane: ring radius `major`, tube radius `minor`.
INLINE float sdf_torus(vec3 p, float major, float minor) {
    vec2 q = vec2(length(vec2(p.x, p.z)) - major, p.y);
    return length(q) - minor;
}

// Distance from p to the segment ab.
INLINE float sdf_segment(vec3 p, vec3 a, vec3 b) {
    vec3 pa = p - a;
    vec3 ba = b - a;
    float len2 = dot(ba, ba);
    float h = len2 > 0.0f ? clamp(dot(pa, ba) / len2, 0.0f, 1.0f) : 0.0f;
    return length(pa - h * ba);
}

// The points within `radius` of the segment ab.
INLINE float sdf_capsule(vec3 p, vec3 a, vec3 b, float radius) {
    return sdf_segment(p, a, b) - radius;
}

// Distance in 2D from w to the segment ab.
INLINE float sdf_segment_2d(vec2 w, vec2 a, vec2 b) {
    vec2 wa = w - a;
    vec2 ba = b - a;
    float h = clamp(dot(wa, ba) / dot(ba, ba), 0.0f, 1.0f);
    return length(wa - h * ba);
}

// Solid cone with its apex at the origin, opening down the -y axis to a base disc of radius
// `base_radius` at y = -height. In the (radial, y) half-plane the solid is the triangle
// (0, 0), (base_radius, -height), (0, -height); its boundary there is the slant edge and
// the base edge (the axis is inside the solid), so the distance is the nearer of the two
// segments, negative inside the triangle.
INLINE float sdf_cone(vec3 p, float base_radius, float height) {
    vec2 w = vec2(length(vec2(p.x, p.z)), p.y);
    vec2 apex = vec2(0.0f, 0.0f);
    vec2 rim = vec2(base_radius, -height);
    vec2 foot = vec2(0.0f, -height);
    float d = min(sdf_segment_2d(w, apex, rim), sdf_segment_2d(w, foot, rim));
    bool inside = w.y <= 0.0f && w.y >= -height && w.x * height <= -w.y * base_radius;
    return inside ? -d : d;
}

// Plane through the points with dot(p, n) = offset (n unit); positive on the side n points.
INLINE float sdf_plane(vec3 p, vec3 n, float offset) {
    return dot(p, n) - offset;
}

// Ellipsoid with semi-axes r, as a bound: (|p / r| − 1) grows at most 1 / min(r) per unit
// of distance, so multiplying by min(r) gives a 1-Lipschitz function that is zero on the
// surface, hence never more than the true distance (and of the right sign).
INLINE float sdf_ellipsoid(vec3 p, vec3 r) {
    return (length(p / r) - 1.0f) * min(r.x, min(r.y, r.z));
}

// Octahedron |x| + |y| + |z| = s. By symmetry the nearest boundary point of a point q in
// the positive octant lies on the face with vertices s·e_x, s·e_y, s·e_z: inside, and
// outside where q's projection onto that face's plane falls inside the face, the distance
// is to the plane; elsewhere it is to the nearest edge of the face.
INLINE float sdf_octahedron(vec3 p, float s) {
    vec3 q = abs(p);
    float plane = (q.x + q.y + q.z - s) * 0.577350269f;
    if (plane <= 0.0f) return plane;
    vec3 f = q - vec3(plane * 0.577350269f);
    if (f.x >= 0.0f && f.y >= 0.0f && f.z >= 0.0f) return plane;
    vec3 ex = vec3(s, 0.0f, 0.0f);
    vec3 ey = vec3(0.0f, s, 0.0f);
    vec3 ez = vec3(0.0f, 0.0f, s);
    return min(sdf_segment(q, ex, ey), min(sdf_segment(q, ey, ez), sdf_segment(q, ez, ex)));
}

SHARED_END
#endif
