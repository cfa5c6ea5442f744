// The notes' cubic Bezier curve in Bernstein form, P(t) = sum b_{i,3}(t) P_i, and its
// derivative. The Bernstein form (not de Casteljau's nested lerps) is used because it gives
// P(0) = P0 and P(1) = P3 exactly in float: the patch tessellator relies on that for edges
// two patches share (shared/geometry/bezier_patch.h).
#ifndef LANTERN_SHARED_BEZIER_H
#define LANTERN_SHARED_BEZIER_H
#include "shared/math/prelude.h"

SHARED_BEGIN

INLINE vec3 bezier_point(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float t) {
    float s = 1.0f - t;
    return (s * s * s) * p0 + (3.0f * s * s * t) * p1 + (3.0f * s * t * t) * p2 + (t * t * t) * p3;
}

// dP/dt = 3 sum b_{i,2}(t) (P_{i+1} - P_i).
INLINE vec3 bezier_tangent(vec3 p0, vec3 p1, vec3 p2, vec3 p3, float t) {
    float s = 1.0f - t;
    return (3.0f * s * s) * (p1 - p0) + (6.0f * s * t) * (p2 - p1) + (3.0f * t * t) * (p3 - p2);
}

// The four cubic Bernstein polynomials at t, and their derivatives.
INLINE vec4 bernstein3(float t) {
    float s = 1.0f - t;
    return vec4(s * s * s, 3.0f * s * s * t, 3.0f * s * t * t, t * t * t);
}

INLINE vec4 bernstein3_derivative(float t) {
    float s = 1.0f - t;
    return vec4(-3.0f * s * s, 3.0f * s * s - 6.0f * s * t, 6.0f * s * t - 3.0f * t * t,
                3.0f * t * t);
}

SHARED_END

#endif
