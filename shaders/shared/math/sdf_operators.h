// The SDF operators: the notes' combinations (union = min, intersection = max, difference
// = max(a, −b)), their smooth versions built on the notes' smin, rounding and onion shells
// of one distance, and the point maps that distort space before a child is evaluated
// (twist, bend, infinite and bounded repetition). Shared by the generated GLSL and the CPU
// evaluator. Distortions are not distance-preserving: the tree's Lipschitz factor
// (engine/sdf) slows the march to stay safe.
#ifndef LANTERN_SHARED_SDF_OPERATORS_H
#define LANTERN_SHARED_SDF_OPERATORS_H
#include "shared/math/prelude.h"

SHARED_BEGIN

INLINE float sdf_union(float a, float b) {
    return min(a, b);
}
INLINE float sdf_intersection(float a, float b) {
    return max(a, b);
}
INLINE float sdf_difference(float a, float b) {
    return max(a, -b);
}

// The notes' smin (Quilez's polynomial blend) with blend radius k > 0: equals min(a, b)
// where |a − b| >= k, and dips below it by at most k / 4 where they are close.
INLINE float sdf_smin(float a, float b, float k) {
    float h = clamp(0.5f + 0.5f * (b - a) / k, 0.0f, 1.0f);
    return mix(b, a, h) - k * h * (1.0f - h);
}

INLINE float sdf_smax(float a, float b, float k) {
    return -sdf_smin(-a, -b, k);
}

INLINE float sdf_smooth_union(float a, float b, float k) {
    return sdf_smin(a, b, k);
}
INLINE float sdf_smooth_intersection(float a, float b, float k) {
    return sdf_smax(a, b, k);
}
INLINE float sdf_smooth_difference(float a, float b, float k) {
    return sdf_smax(a, -b, k);
}

// Which child's material a combination shows: the one whose surface is the result's.
// 1 picks b, 0 picks a.
INLINE float sdf_pick_union(float a, float b) {
    return b < a ? 1.0f : 0.0f;
}
INLINE float sdf_pick_intersection(float a, float b) {
    return b > a ? 1.0f : 0.0f;
}
INLINE float sdf_pick_difference(float a, float b) {
    return -b > a ? 1.0f : 0.0f;
}

// Inflates the surface by r (rounds its edges).
INLINE float sdf_round(float d, float r) {
    return d - r;
}
// A shell of thickness 2t around the surface.
INLINE float sdf_onion(float d, float t) {
    return abs(d) - t;
}

// The notes' twist: the point turns about the y axis by an angle growing with its height
// (k radians per unit of y).
INLINE vec3 sdf_twist(vec3 p, float k) {
    float a = k * p.y;
    float c = cos(a);
    float s = sin(a);
    return vec3(c * p.x - s * p.z, p.y, s * p.x + c * p.z);
}

// Bend: the point turns in the xy plane by an angle growing with its x (k radians per
// unit of x), curling a shape laid along x.
INLINE vec3 sdf_bend(vec3 p, float k) {
    float a = k * p.x;
    float c = cos(a);
    float s = sin(a);
    return vec3(c * p.x - s * p.y, s * p.x + c * p.y, p.z);
}

// The notes' infinite repetition, mod(p + c/2, c) − c/2, on each axis whose period is > 0.
INLINE float sdf_repeat_axis(float x, float c) {
    return c > 0.0f ? x + 0.5f * c - c * floor((x + 0.5f * c) / c) - 0.5f * c : x;
}

INLINE vec3 sdf_repeat(vec3 p, vec3 c) {
    return vec3(sdf_repeat_axis(p.x, c.x), sdf_repeat_axis(p.y, c.y), sdf_repeat_axis(p.z, c.z));
}

// Repetition limited to the copies -n..n along each axis (2n + 1 copies): the point moves
// to the nearest copy's cell, clamped to the last copy.
INLINE float sdf_repeat_limited_axis(float x, float c, float n) {
    return c > 0.0f ? x - c * clamp(floor(x / c + 0.5f), -n, n) : x;
}

INLINE vec3 sdf_repeat_limited(vec3 p, vec3 c, vec3 n) {
    return vec3(sdf_repeat_limited_axis(p.x, c.x, n.x), sdf_repeat_limited_axis(p.y, c.y, n.y),
                sdf_repeat_limited_axis(p.z, c.z, n.z));
}

// An affine inverse transform as three rows (xyz: the 3×3 part, w: translation).
INLINE vec3 sdf_apply_rows(vec3 p, vec4 r0, vec4 r1, vec4 r2) {
    vec4 h = vec4(p, 1.0f);
    return vec3(dot(r0, h), dot(r1, h), dot(r2, h));
}

SHARED_END
#endif
