// The force fields of implicit surfaces (the notes' Appendix D; shared/geometry/implicit.h
// says which), as pure functions: the polygoniser (implicit.h) and the ray tracer
// (shared/geometry/implicit_trace.h) both sum them.
#ifndef LANTERN_SHARED_IMPLICIT_FIELD_H
#define LANTERN_SHARED_IMPLICIT_FIELD_H
#include "shared/math/prelude.h"

SHARED_BEGIN

const uint IMPLICIT_BLOBBY = 0u;
const uint IMPLICIT_METABALLS = 1u;
const uint IMPLICIT_SOFT_OBJECTS = 2u;

// A directly traced surface's finest ray segment is its box's diagonal over this
// (shared/geometry/implicit_trace.h).
const float IMPLICIT_TRACE_LEAVES = 8192.0f;

// Each falls monotonically with distance from its centre (for a > 0), so over a set of
// points it lies between its values at the set's farthest and nearest points.
// F_k and dF_k/d(r²) at squared distance r2.
INLINE vec2 implicit_ball_field(uint field, float a, float b, float r2) {
    float b2 = b * b;
    if (field == IMPLICIT_BLOBBY) {
        float e = a * exp(-r2 / b2);
        return vec2(e, -e / b2);
    }
    if (r2 >= b2) return vec2(0.0f);
    if (field == IMPLICIT_METABALLS) {
        if (9.0f * r2 < b2) return vec2(a * (1.0f - 3.0f * r2 / b2), -3.0f * a / b2);
        float r = sqrt(r2);
        float s = 1.0f - r / b;
        // d/d(r²) = (d/dr) / (2r)
        return vec2(1.5f * a * s * s, r > 0.0f ? -1.5f * a * s / (b * r) : 0.0f);
    }
    float q = r2 / b2;
    return vec2(a * (1.0f - (4.0f / 9.0f) * q * q * q + (17.0f / 9.0f) * q * q - (22.0f / 9.0f) * q),
                a / b2 * (-(12.0f / 9.0f) * q * q + (34.0f / 9.0f) * q - 22.0f / 9.0f));
}

SHARED_END

#endif
