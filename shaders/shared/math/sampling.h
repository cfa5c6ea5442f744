// Warping uniform random numbers to the distributions the integrators sample.
#ifndef LANTERN_SHARED_SAMPLING_H
#define LANTERN_SHARED_SAMPLING_H
#include "shared/math/constants.h"

SHARED_BEGIN

// An orthonormal basis around unit vector n without a branch on its direction
// (Duff et al., "Building an Orthonormal Basis, Revisited", JCGT 2017).
INLINE void orthonormal_basis(vec3 n, OUT(vec3) t, OUT(vec3) b) {
    float s = n.z >= 0.0f ? 1.0f : -1.0f;
    float a = -1.0f / (s + n.z);
    float c = n.x * n.y * a;
    t = vec3(1.0f + s * n.x * n.x * a, s * c, -s * n.x);
    b = vec3(c, s + n.y * n.y * a, -n.y);
}

INLINE vec3 to_world(vec3 local, vec3 n) {
    vec3 t;
    vec3 b;
    orthonormal_basis(n, t, b);
    return local.x * t + local.y * b + local.z * n;
}

// Shirley–Chiu concentric map of the square to the unit disk (keeps strata compact).
INLINE vec2 sample_concentric_disk(vec2 u) {
    vec2 p = 2.0f * u - vec2(1.0f);
    if (p.x == 0.0f && p.y == 0.0f) return vec2(0.0f);
    float r;
    float theta;
    if (abs(p.x) > abs(p.y)) {
        r = p.x;
        theta = (PI / 4.0f) * (p.y / p.x);
    } else {
        r = p.y;
        theta = (PI / 2.0f) - (PI / 4.0f) * (p.x / p.y);
    }
    return r * vec2(cos(theta), sin(theta));
}

// Cosine-weighted direction about +z; pdf = cos(theta) / pi.
INLINE vec3 sample_cosine_hemisphere(vec2 u) {
    vec2 d = sample_concentric_disk(u);
    float z = sqrt(max(0.0f, 1.0f - d.x * d.x - d.y * d.y));
    return vec3(d.x, d.y, z);
}

INLINE vec3 sample_uniform_sphere(vec2 u) {
    float z = 1.0f - 2.0f * u.x;
    float r = sqrt(max(0.0f, 1.0f - z * z));
    float phi = TWO_PI * u.y;
    return vec3(r * cos(phi), r * sin(phi), z);
}

// Barycentric weights (of v1, v2) of a uniformly distributed point on a triangle.
INLINE vec2 sample_triangle_barycentrics(vec2 u) {
    float su = sqrt(u.x);
    return vec2(1.0f - su, u.y * su);
}

// Veach's power heuristic (beta = 2) for multiple importance sampling.
INLINE float power_heuristic(float pdf_a, float pdf_b) {
    float a = pdf_a * pdf_a;
    float b = pdf_b * pdf_b;
    return a + b > 0.0f ? a / (a + b) : 0.0f;
}

SHARED_END
#endif
