// The form-factor math of the notes' radiosity section, without visibility (that needs
// rays: shared/integrators/form_factor_visibility.h). The notes' kernel between two points,
//     dF = cos(theta_i) cos(theta_j) / (pi r^2) dA_j,
// is integrated over patch j in closed form (Lambert's contour integral: the
// differential-area-to-polygon form factor) or sampled (Monte Carlo); the hemicube's
// pixels carry the same kernel's delta form factors.
#ifndef LANTERN_SHARED_FORM_FACTOR_H
#define LANTERN_SHARED_FORM_FACTOR_H
#include "shared/math/sampling.h"

SHARED_BEGIN

// The notes' kernel cos(theta_x) cos(theta_y) / (pi r^2) between point x (normal nx) and
// point y (normal ny); 0 when either faces away.
INLINE float form_factor_kernel(vec3 x, vec3 nx, vec3 y, vec3 ny) {
    vec3 d = y - x;
    float r2 = dot(d, d);
    if (!(r2 > 0.0f)) return 0.0f;
    float r = sqrt(r2);
    float cos_x = dot(nx, d) / r;
    float cos_y = -dot(ny, d) / r;
    if (cos_x <= 0.0f || cos_y <= 0.0f) return 0.0f;
    return cos_x * cos_y / (PI * r2);
}

// A point of the triangle, uniform in area for uniform u.
INLINE vec3 triangle_point(vec3 a, vec3 b, vec3 c, vec2 u) {
    vec2 w = sample_triangle_barycentrics(u);
    return (1.0f - w.x - w.y) * a + w.x * b + w.y * c;
}

// The part of triangle (a, b, c) on or above the plane through x with normal n
// (Sutherland-Hodgman): a polygon of `count` <= 4 vertices q0..q3, in the triangle's order.
INLINE uint clip_triangle_above(vec3 x, vec3 n, vec3 a, vec3 b, vec3 c, OUT(vec3) q0,
                                OUT(vec3) q1, OUT(vec3) q2, OUT(vec3) q3) {
    vec3 tri[3];
    tri[0] = a;
    tri[1] = b;
    tri[2] = c;
    float d[3];
    for (uint k = 0u; k < 3u; ++k) d[k] = dot(n, tri[k] - x);
    vec3 poly[4];
    poly[3] = c;
    uint count = 0u;
    for (uint k = 0u; k < 3u; ++k) {
        uint k1 = (k + 1u) % 3u;
        bool in0 = d[k] >= 0.0f;
        bool in1 = d[k1] >= 0.0f;
        if (in0) {
            poly[count] = tri[k];
            count += 1u;
        }
        if (in0 != in1) {
            float t = d[k] / (d[k] - d[k1]);
            poly[count] = tri[k] + t * (tri[k1] - tri[k]);
            count += 1u;
        }
    }
    q0 = poly[0];
    q1 = poly[1];
    q2 = poly[2];
    q3 = poly[3];
    return count;
}

// Lambert's formula for the form factor from a differential area at x (unit normal n) to
// a convex polygon q0..q(count-1) above x's tangent plane, facing either way: the kernel
// integrated over the polygon exactly,
//     F = |sum_k gamma_k n . (r_k x r_k+1) / |r_k x r_k+1|| / (2 pi),
// where r_k are the directions to the vertices and gamma_k the angles between consecutive
// ones. No visibility.
INLINE float form_factor_point_polygon(vec3 x, vec3 n, vec3 q0, vec3 q1, vec3 q2, vec3 q3,
                                       uint count) {
    if (count < 3u) return 0.0f;
    vec3 poly[4];
    poly[0] = q0;
    poly[1] = q1;
    poly[2] = q2;
    poly[3] = q3;
    float sum = 0.0f;
    for (uint k = 0u; k < count; ++k) {
        vec3 r0 = poly[k] - x;
        vec3 r1 = poly[(k + 1u) % count] - x;
        float l0 = length(r0);
        float l1 = length(r1);
        if (!(l0 > 0.0f) || !(l1 > 0.0f)) continue;
        r0 /= l0;
        r1 /= l1;
        vec3 cr = cross(r0, r1);
        float s = length(cr);
        if (!(s > 1e-12f)) continue; // an edge seen end-on adds nothing
        float gamma = atan(s, dot(r0, r1));
        sum += gamma * dot(n, cr) / s;
    }
    return abs(sum) / TWO_PI;
}

// The same for a triangle, clipped to x's hemisphere first.
INLINE float form_factor_point_triangle(vec3 x, vec3 n, vec3 a, vec3 b, vec3 c) {
    vec3 q0;
    vec3 q1;
    vec3 q2;
    vec3 q3;
    uint count = clip_triangle_above(x, n, a, b, c, q0, q1, q2, q3);
    return form_factor_point_polygon(x, n, q0, q1, q2, q3, count);
}

// A point of a convex polygon of 3 or 4 vertices, uniform in area for uniform u.
INLINE vec3 polygon_point(vec3 q0, vec3 q1, vec3 q2, vec3 q3, uint count, vec2 u) {
    if (count < 4u) return triangle_point(q0, q1, q2, u);
    float a0 = length(cross(q1 - q0, q2 - q0));
    float a1 = length(cross(q2 - q0, q3 - q0));
    float split = a0 / max(a0 + a1, 1e-30f);
    if (u.x < split) return triangle_point(q0, q1, q2, vec2(u.x / split, u.y));
    return triangle_point(q0, q2, q3, vec2((u.x - split) / max(1.0f - split, 1e-30f), u.y));
}

// Whether any of the triangle's corners lies in front of the plane through p with unit
// normal n, beyond a tolerance relative to the coordinates' magnitude (coplanar patches of
// one wall must not see each other through rounding).
INLINE bool triangle_in_front(vec3 p, vec3 n, vec3 a, vec3 b, vec3 c) {
    vec3 m = max(max(abs(a), abs(b)), max(abs(c), abs(p)));
    float eps = 1e-5f * (1.0f + max(max(m.x, m.y), m.z));
    return dot(n, a - p) > eps || dot(n, b - p) > eps || dot(n, c - p) > eps;
}

// --- Hemicube (the notes' "half-cube") ---
// A cube of half-side 1 around the patch centre, top face z = 1 of resolution x resolution
// pixels and four side faces of resolution x resolution/2 pixels (z in (0, 1)): 3 res^2 in
// all. Each pixel's delta form factor is the kernel at the pixel times its area; they sum
// to ~1 over the hemisphere.
INLINE uint hemicube_pixel_count(uint resolution) { return 3u * resolution * resolution; }

// The pixel's direction in the patch's frame (z along the normal, not normalized) and its
// delta form factor.
INLINE void hemicube_pixel(uint pixel, uint resolution, OUT(vec3) dir, OUT(float) delta_ff) {
    float step = 2.0f / float(resolution);
    float area = step * step;
    uint top = resolution * resolution;
    if (pixel < top) {
        float x = -1.0f + (float(pixel % resolution) + 0.5f) * step;
        float y = -1.0f + (float(pixel / resolution) + 0.5f) * step;
        dir = vec3(x, y, 1.0f);
        float q = x * x + y * y + 1.0f;
        delta_ff = area / (PI * q * q);
        return;
    }
    uint face_pixels = resolution * (resolution / 2u);
    uint q = pixel - top;
    uint face = q / face_pixels;
    uint r = q % face_pixels;
    float a = -1.0f + (float(r % resolution) + 0.5f) * step;
    float z = (float(r / resolution) + 0.5f) * step;
    if (face == 0u)
        dir = vec3(1.0f, a, z);
    else if (face == 1u)
        dir = vec3(-1.0f, a, z);
    else if (face == 2u)
        dir = vec3(a, 1.0f, z);
    else
        dir = vec3(a, -1.0f, z);
    float s = a * a + z * z + 1.0f;
    delta_ff = z * area / (PI * s * s);
}

SHARED_END
#endif
