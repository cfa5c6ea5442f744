// Fresnel equations and Snell's law (the notes' Fresnel term, exactly).
#ifndef LANTERN_SHARED_FRESNEL_H
#define LANTERN_SHARED_FRESNEL_H
#include "shared/math/constants.h"

SHARED_BEGIN

// s- and p-polarised reflectances of a dielectric interface. cos_i >= 0 is the cosine of
// incidence on the incident side; eta = n_transmitted / n_incident. TIR gives 1.
INLINE vec2 fresnel_dielectric_sp(float cos_i, float eta) {
    float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return vec2(1.0f);
    float cos_t = sqrt(1.0f - sin2_t);
    float rs = (cos_i - eta * cos_t) / (cos_i + eta * cos_t);
    float rp = (eta * cos_i - cos_t) / (eta * cos_i + cos_t);
    return vec2(rs * rs, rp * rp);
}

// Unpolarised reflectance: the mean of the two polarisations.
INLINE float fresnel_dielectric(float cos_i, float eta) {
    vec2 r = fresnel_dielectric_sp(cos_i, eta);
    return 0.5f * (r.x + r.y);
}

// Schlick's approximation for conductors (glTF's metallic workflow).
INLINE vec3 fresnel_schlick(vec3 f0, float cos_theta) {
    float m = clamp(1.0f - cos_theta, 0.0f, 1.0f);
    float m2 = m * m;
    return f0 + (vec3(1.0f) - f0) * (m2 * m2 * m);
}

// Snell's law. `w` points away from the surface on the incident side, `n` is on that side
// too; eta = n_transmitted / n_incident. Returns false on total internal reflection.
INLINE bool refract_direction(vec3 w, vec3 n, float eta, OUT(vec3) wt) {
    float cos_i = dot(n, w);
    float sin2_t = (1.0f - cos_i * cos_i) / (eta * eta);
    if (sin2_t >= 1.0f) return false;
    float cos_t = sqrt(1.0f - sin2_t);
    wt = -w / eta + (cos_i / eta - cos_t) * n;
    return true;
}

INLINE vec3 reflect_direction(vec3 w, vec3 n) { return 2.0f * dot(w, n) * n - w; }

SHARED_END
#endif
