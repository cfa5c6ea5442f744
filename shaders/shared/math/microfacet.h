// The GGX (Trowbridge–Reitz) microfacet distribution, anisotropic, in a local frame whose z
// axis is the surface normal: D, Smith's masking, and sampling of visible normals (Heitz,
// "Sampling the GGX Distribution of Visible Normals", JCGT 2018).
#ifndef LANTERN_SHARED_MICROFACET_H
#define LANTERN_SHARED_MICROFACET_H
#include "shared/math/constants.h"

SHARED_BEGIN

const float MIN_ALPHA = 1e-3f;

INLINE float ggx_d(vec3 h, vec2 alpha) {
    if (h.z <= 0.0f) return 0.0f;
    float x = h.x / alpha.x;
    float y = h.y / alpha.y;
    float k = x * x + y * y + h.z * h.z;
    return 1.0f / (PI * alpha.x * alpha.y * k * k);
}

INLINE float ggx_lambda(vec3 w, vec2 alpha) {
    float z2 = w.z * w.z;
    if (z2 <= 0.0f) return 0.0f;
    float t = (alpha.x * alpha.x * w.x * w.x + alpha.y * alpha.y * w.y * w.y) / z2;
    return 0.5f * (-1.0f + sqrt(1.0f + t));
}

INLINE float ggx_g1(vec3 w, vec2 alpha) { return 1.0f / (1.0f + ggx_lambda(w, alpha)); }

// Height-correlated masking-shadowing.
INLINE float ggx_g2(vec3 wo, vec3 wi, vec2 alpha) {
    return 1.0f / (1.0f + ggx_lambda(wo, alpha) + ggx_lambda(wi, alpha));
}

// Density of visible normals seen from w (either hemisphere): G1(w) |w·h| D(h) / |w.z|.
INLINE float ggx_visible_pdf(vec3 w, vec3 h, vec2 alpha) {
    if (w.z == 0.0f) return 0.0f;
    return ggx_g1(w, alpha) * abs(dot(w, h)) * ggx_d(h, alpha) / abs(w.z);
}

// A microfacet normal (upper hemisphere) distributed as the visible normals from w.
INLINE vec3 ggx_sample_visible(vec3 w, vec2 alpha, vec2 u) {
    vec3 v = normalize(vec3(alpha.x * w.x, alpha.y * w.y, w.z));
    if (v.z < 0.0f) v = -v;
    float len2 = v.x * v.x + v.y * v.y;
    vec3 t1 = len2 > 0.0f ? vec3(-v.y, v.x, 0.0f) / sqrt(len2) : vec3(1.0f, 0.0f, 0.0f);
    vec3 t2 = cross(v, t1);
    float r = sqrt(u.x);
    float phi = TWO_PI * u.y;
    float p1 = r * cos(phi);
    float p2 = r * sin(phi);
    float s = 0.5f * (1.0f + v.z);
    p2 = (1.0f - s) * sqrt(max(0.0f, 1.0f - p1 * p1)) + s * p2;
    vec3 nh = p1 * t1 + p2 * t2 + sqrt(max(0.0f, 1.0f - p1 * p1 - p2 * p2)) * v;
    return normalize(vec3(alpha.x * nh.x, alpha.y * nh.y, max(1e-6f, nh.z)));
}

// glTF/Disney: alpha = roughness², stretched by anisotropy in (-1, 1) along x or y.
INLINE vec2 ggx_alpha(float roughness, float anisotropy) {
    float a = max(roughness * roughness, MIN_ALPHA);
    float aspect = sqrt(1.0f - 0.9f * abs(anisotropy));
    vec2 alpha = vec2(max(a / aspect, MIN_ALPHA), max(a * aspect, MIN_ALPHA));
    if (anisotropy < 0.0f) alpha = vec2(alpha.y, alpha.x);
    return alpha;
}

SHARED_END
#endif
