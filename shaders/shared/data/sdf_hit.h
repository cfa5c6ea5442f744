// How an SDF hit travels through the (t, u, v) of a ray query: u carries the unit normal
// (octahedral map, 14 bits per coordinate, bit 30 set so that the bits always form a
// finite, normal float that copies unchanged), v the material index as a float. The
// sphere tracer (shared/integrators/sphere_trace.h) encodes, shared/math/surface.h decodes.
#ifndef LANTERN_SHARED_SDF_HIT_H
#define LANTERN_SHARED_SDF_HIT_H
#include "shared/math/prelude.h"

SHARED_BEGIN

INLINE float sdf_sign_not_zero(float x) {
    return x >= 0.0f ? 1.0f : -1.0f;
}

INLINE float sdf_encode_normal(vec3 n) {
    float l1 = abs(n.x) + abs(n.y) + abs(n.z);
    vec2 e = vec2(n.x, n.y) / l1;
    if (n.z < 0.0f)
        e = vec2((1.0f - abs(e.y)) * sdf_sign_not_zero(e.x),
                 (1.0f - abs(e.x)) * sdf_sign_not_zero(e.y));
    vec2 q = clamp(e * 0.5f + vec2(0.5f), vec2(0.0f), vec2(1.0f)) * 16383.0f + vec2(0.5f);
    uint bits = 0x40000000u | (uint(q.x) << 14u) | uint(q.y);
    return uintBitsToFloat(bits);
}

INLINE vec3 sdf_decode_normal(float u) {
    uint bits = floatBitsToUint(u);
    vec2 e =
        vec2(float((bits >> 14u) & 16383u), float(bits & 16383u)) * (2.0f / 16383.0f) - vec2(1.0f);
    vec3 n = vec3(e.x, e.y, 1.0f - abs(e.x) - abs(e.y));
    if (n.z < 0.0f) {
        float x = (1.0f - abs(e.y)) * sdf_sign_not_zero(e.x);
        float y = (1.0f - abs(e.x)) * sdf_sign_not_zero(e.y);
        n.x = x;
        n.y = y;
    }
    return normalize(n);
}

SHARED_END
#endif
