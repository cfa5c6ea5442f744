// The notes' two distance fields of a cubic Bezier curve (here as a tube of a radius):
// iterative, the minimum distance to n chords of the curve sampled at even parameters;
// adaptive, de Casteljau halving (the notes' Q and R control points) that skips every
// sub-curve whose control-point box is farther than the best distance found so far and
// stops where a sub-curve's control polygon is flat, measuring its chord.
#ifndef LANTERN_SHARED_SDF_BEZIER_H
#define LANTERN_SHARED_SDF_BEZIER_H
#include "shared/math/bezier.h"
#include "shared/math/constants.h"
#include "shared/math/sdf_primitives.h"

SHARED_BEGIN

INLINE float sdf_bezier_iterative(vec3 p, vec3 p0, vec3 p1, vec3 p2, vec3 p3, float radius,
                                  uint segments) {
    float best = FLOAT_MAX;
    vec3 a = p0;
    for (uint i = 1u; i <= segments; ++i) {
        vec3 b = bezier_point(p0, p1, p2, p3, float(i) / float(segments));
        best = min(best, sdf_segment(p, a, b));
        a = b;
    }
    return best - radius;
}

// Distance from p to the box [lo, hi] (0 inside).
INLINE float sdf_box_distance(vec3 p, vec3 lo, vec3 hi) {
    vec3 d = max(max(lo - p, p - hi), vec3(0.0f));
    return length(d);
}

const uint BEZIER_MAX_DEPTH = 10u;

INLINE float sdf_bezier_adaptive(vec3 p, vec3 p0, vec3 p1, vec3 p2, vec3 p3, float radius,
                                 uint max_depth, float flatness) {
    // Depth-first stack of sub-curves (four control points and a depth each); halving
    // pushes the right half and goes on with the left, so it never holds more than
    // max_depth + 1 entries.
    vec3 stack[4u * (BEZIER_MAX_DEPTH + 1u)];
    uint depth_of[BEZIER_MAX_DEPTH + 1u];
    uint depth_cap = min(max_depth, BEZIER_MAX_DEPTH);
    uint sp = 0u;
    vec3 c0 = p0;
    vec3 c1 = p1;
    vec3 c2 = p2;
    vec3 c3 = p3;
    uint depth = 0u;
    float best = FLOAT_MAX;
    while (true) {
        vec3 lo = min(min(c0, c1), min(c2, c3));
        vec3 hi = max(max(c0, c1), max(c2, c3));
        bool skip = sdf_box_distance(p, lo, hi) >= best;
        bool flat_enough = max(sdf_segment(c1, c0, c3), sdf_segment(c2, c0, c3)) <= flatness;
        if (!skip && (flat_enough || depth >= depth_cap)) {
            best = min(best, sdf_segment(p, c0, c3));
            skip = true;
        }
        if (skip) {
            if (sp == 0u) break;
            sp -= 1u;
            c0 = stack[4u * sp];
            c1 = stack[4u * sp + 1u];
            c2 = stack[4u * sp + 2u];
            c3 = stack[4u * sp + 3u];
            depth = depth_of[sp];
            continue;
        }
        // The notes' halving: Q0..Q3 the left half, R3..R0 the right.
        vec3 q1 = 0.5f * (c0 + c1);
        vec3 m = 0.5f * (c1 + c2);
        vec3 r1 = 0.5f * (c2 + c3);
        vec3 q2 = 0.5f * (q1 + m);
        vec3 r2 = 0.5f * (m + r1);
        vec3 mid = 0.5f * (q2 + r2);
        stack[4u * sp] = mid;
        stack[4u * sp + 1u] = r2;
        stack[4u * sp + 2u] = r1;
        stack[4u * sp + 3u] = c3;
        depth_of[sp] = depth + 1u;
        sp += 1u;
        c1 = q1;
        c2 = q2;
        c3 = mid;
        depth += 1u;
    }
    return best - radius;
}

SHARED_END
#endif
