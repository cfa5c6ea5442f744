// CSG shapes by ray intervals (the notes' Appendix A): a tree of analytic solids (sphere,
// box, capped and infinite cylinder, cone, torus) combined by union, intersection and
// difference, whose hit and normal are exact (no marching).
//
// The notes fire the ray at both children of every node, list in t order every point where
// it enters or leaves one of them, and keep at each node the points where that node's state
// machine changes state. Here the tree's state is a boolean function of which solids the
// ray is in, so the same thing is done once for the whole tree: every solid gives its
// intervals along the ray's whole line (one for the convex solids, two for a torus), their
// ends are walked in t order with one bit per solid saying whether the ray is inside it,
// and the first end (beyond the origin, before t_max) at which the tree's function changes
// value is the hit. That end belongs to one solid; the hit takes its material and its
// normal, turned over where the tree's state and the solid's change the opposite way (the
// cut face of a difference). No list is kept per node, so nothing is capped but the
// number of solids (CSG_MAX_SOLIDS; engine/scene/json_csg.cpp refuses more).
//
// A PRIM_CSG primitive (shared/data/scene_data.h): p0, p1 its world box; p2.x the index
// of its first node record in shading[], p2.y their count (uint bits | CSG_BITS). The records are the
// tree in postfix order (engine/render/flat_scene.cpp writes them); each is a
// GpuTriangleShading read as: n0_u0, n1_v0, n2_u1 the rows of a solid's world-to-local map
// (3 x 4, the translation in w; the ray is mapped with its direction unnormalised, so t is
// the same in both spaces), uv.xyz the solid's parameters, uv.w (uint bits) its kind
// (CSG_*) | material << CSG_MATERIAL_SHIFT | CSG_BITS; an operation's record holds its kind
// (| CSG_BITS) in uv.w only. A hit carries its normal and material in (u, v) as an SDF hit does
// (shared/data/sdf_hit.h).
//
// A PRIM_CSG primitive whose p2.z is CSG_SHAPE_IMPLICIT | CSG_BITS is an implicit surface
// traced directly (shared/geometry/implicit_trace.h): the traversal tests it here too, so
// every traversal, the feature flag and the Embree user geometry serve both.
//
// Included INSIDE a kernel context (it reads shading[]); in GLSL by common/bvh_traverse.glsl
// where the scene has CSG shapes (SCENE_CSG), in C++ by engine/cpu/embree_scene.cpp's
// user geometry. No include guard in C++.

#ifndef __cplusplus
#ifndef LANTERN_SHARED_CSG_H
#define LANTERN_SHARED_CSG_H
#endif
#endif

// Implicit surfaces traced directly share the primitive kind (their p2.z says so).
#include "shared/geometry/implicit_trace.h"

// Both roots of a t^2 + 2 b t + c = 0 (a > 0), given disc = b^2 - a c >= 0: the one that
// avoids cancellation, then the other from the product c / a.
INLINE vec2 csg_roots(float a, float b, float c, float disc) {
    float q = -(b + (b >= 0.0f ? sqrt(disc) : -sqrt(disc)));
    if (q == 0.0f) return vec2(0.0f);
    float t0 = q / a;
    float t1 = c / q;
    return vec2(min(t0, t1), max(t0, t1));
}

// Clips the interval `iv` to where lo <= o + t d <= hi along one axis.
INLINE vec2 csg_slab(vec2 iv, float o, float d, float lo, float hi) {
    if (d == 0.0f) return (o < lo || o > hi) ? vec2(CSG_FAR, -CSG_FAR) : iv;
    float ta = (lo - o) / d;
    float tb = (hi - o) / d;
    return vec2(max(iv.x, min(ta, tb)), min(iv.y, max(ta, tb)));
}

// Where x^2 + z^2 <= radius^2 along o + t d: the infinite cylinder about y. disc is written
// a (r^2 - |o_perp|^2), with o_perp the part of o across d, as intersect_sphere does.
INLINE vec2 csg_cylinder_xz(vec3 o, vec3 d, float radius) {
    vec2 o2 = vec2(o.x, o.z);
    vec2 d2 = vec2(d.x, d.z);
    float a = dot(d2, d2);
    float c = dot(o2, o2) - radius * radius;
    if (a == 0.0f) return c > 0.0f ? vec2(CSG_FAR, -CSG_FAR) : vec2(-CSG_FAR, CSG_FAR);
    float b = dot(o2, d2);
    vec2 perp = o2 - (b / a) * d2;
    float disc = a * (radius * radius - dot(perp, perp));
    if (disc < 0.0f) return vec2(CSG_FAR, -CSG_FAR);
    return csg_roots(a, b, c, disc);
}

// The cone of shared/math/sdf_primitives.h's sdf_cone: apex at the origin, base disc of
// radius r at y = -h. Inside the slab -h <= y <= 0 the double cone x^2 + z^2 <= (k y)^2
// (k = r / h) is the cone itself, so the solid is {q(t) <= 0} clipped to the slab, where q
// is a quadratic whose leading coefficient may have either sign (then {q <= 0} is one
// interval or the line minus one); the clipped set is convex, so one interval.
INLINE vec2 csg_cone(vec3 o, vec3 d, float r, float h) {
    float k2 = (r / h) * (r / h);
    float a = d.x * d.x + d.z * d.z - k2 * d.y * d.y;
    float b = o.x * d.x + o.z * d.z - k2 * o.y * d.y;
    float c = o.x * o.x + o.z * o.z - k2 * o.y * o.y;
    vec2 slab = csg_slab(vec2(-CSG_FAR, CSG_FAR), o.y, d.y, -h, 0.0f);
    if (!(slab.x <= slab.y)) return vec2(CSG_FAR, -CSG_FAR);
    vec2 lo = vec2(CSG_FAR, -CSG_FAR); // {q <= 0} as up to two pieces
    vec2 hi = vec2(CSG_FAR, -CSG_FAR);
    if (a == 0.0f) {
        if (b > 0.0f)
            lo = vec2(-CSG_FAR, -c / (2.0f * b));
        else if (b < 0.0f)
            lo = vec2(-c / (2.0f * b), CSG_FAR);
        else if (c <= 0.0f)
            lo = vec2(-CSG_FAR, CSG_FAR);
    } else {
        float disc = b * b - a * c;
        if (a > 0.0f) {
            if (disc >= 0.0f) lo = csg_roots(a, b, c, disc);
        } else if (disc < 0.0f) {
            lo = vec2(-CSG_FAR, CSG_FAR);
        } else {
            vec2 rt = csg_roots(-a, -b, -c, disc); // the same roots, of -q
            lo = vec2(-CSG_FAR, rt.x);
            hi = vec2(rt.y, CSG_FAR);
        }
    }
    lo = vec2(max(lo.x, slab.x), min(lo.y, slab.y));
    hi = vec2(max(hi.x, slab.x), min(hi.y, slab.y));
    bool has_lo = lo.x <= lo.y;
    bool has_hi = hi.x <= hi.y;
    if (has_lo && has_hi) return vec2(min(lo.x, hi.x), max(lo.y, hi.y)); // meet at the apex
    if (has_lo) return lo;
    if (has_hi) return hi;
    return vec2(CSG_FAR, -CSG_FAR);
}

// The monic quartic x^4 + c.w x^3 + c.z x^2 + c.y x + c.x, its derivative over 4 (monic
// cubic) and that one's over 3 (monic quadratic), at x.
INLINE float csg_quartic(vec4 c, float x) {
    return (((x + c.w) * x + c.z) * x + c.y) * x + c.x;
}
INLINE float csg_cubic(vec4 c, float x) {
    return ((x + 0.75f * c.w) * x + 0.5f * c.z) * x + 0.25f * c.y;
}

// A root of f (csg_quartic or csg_cubic of c, by `cubic`) in [a, b], where f(a) and f(b)
// have opposite signs (or one is 0), by bisection: CSG_BISECTIONS halvings.
INLINE float csg_bisect(vec4 c, bool cubic, float a, float b) {
    float fa = cubic ? csg_cubic(c, a) : csg_quartic(c, a);
    for (uint i = 0u; i < CSG_BISECTIONS; ++i) {
        float m = 0.5f * (a + b);
        float fm = cubic ? csg_cubic(c, m) : csg_quartic(c, m);
        if ((fm < 0.0f) == (fa < 0.0f) && fm != 0.0f) {
            a = m;
            fa = fm;
        } else {
            b = m;
        }
    }
    return 0.5f * (a + b);
}

// The torus of sdf_torus (ring radius R in the xz plane, tube radius r): its intervals
// along o + t d, up to two (x..y and z..w). The quartic (|p|^2 + R^2 - r^2)^2 = 4 R^2
// (x^2 + z^2) is solved along the unit direction from where the line enters the bounding
// sphere (radius R + r), which keeps its coefficients small; its real roots are isolated
// without a closed form: the roots of the quadratic (the quartic's second derivative) split
// the chord into pieces where the cubic (its first derivative) is monotone, whose roots,
// found by bisection, split it into pieces where the quartic is; each of those with a
// change of sign holds one root, found by bisection too. A tangent touch (a double root
// without a change of sign) is no crossing.
INLINE vec4 csg_torus(vec3 o, vec3 d, float R, float r) {
    vec4 none = vec4(CSG_FAR, -CSG_FAR, CSG_FAR, -CSG_FAR);
    float len = length(d);
    if (!(len > 0.0f)) return none;
    vec3 dn = d / len;
    float rb = R + r;
    float b0 = dot(o, dn);
    vec3 perp = o - b0 * dn;
    float disc = rb * rb - dot(perp, perp);
    if (disc <= 0.0f) return none;
    float half_chord = sqrt(disc);
    float s0 = -b0 - half_chord; // along dn from o
    float span = 2.0f * half_chord;
    vec3 p = o + s0 * dn;
    // In x along dn from p: |p + x dn|^2 = x^2 + 2 e x + g; x^2 + z^2 of it = m x^2 + 2 f x + n.
    float e = dot(p, dn);
    float g = dot(p, p) + R * R - r * r;
    float m = dn.x * dn.x + dn.z * dn.z;
    float f = p.x * dn.x + p.z * dn.z;
    float n = p.x * p.x + p.z * p.z;
    float fr = 4.0f * R * R;
    vec4 c = vec4(g * g - fr * n, 4.0f * e * g - 2.0f * fr * f,
                  4.0f * e * e + 2.0f * g - fr * m, 4.0f * e);
    // Critical points of the cubic: roots of 3 x^2 + 1.5 c.w x + 0.5 c.z, as x^2 + B x + C.
    float qb = 0.5f * c.w;
    float qc = c.z / 6.0f;
    float qd = 0.25f * qb * qb - qc;
    float cut[4]; // ends of the cubic's monotone pieces inside (0, span), in order
    uint cuts = 0u;
    if (qd > 0.0f) {
        float sq = sqrt(qd);
        float x0 = -0.5f * qb - sq;
        float x1 = -0.5f * qb + sq;
        if (x0 > 0.0f && x0 < span) cut[cuts++] = x0;
        if (x1 > 0.0f && x1 < span) cut[cuts++] = x1;
    }
    // The quartic's critical points: the cubic's roots, one per monotone piece with a sign change.
    float crit[5];
    uint crits = 0u;
    crit[crits++] = 0.0f;
    float lo = 0.0f;
    for (uint i = 0u; i <= cuts; ++i) {
        float hi = i < cuts ? cut[i] : span;
        float flo = csg_cubic(c, lo);
        float fhi = csg_cubic(c, hi);
        if ((flo < 0.0f) != (fhi < 0.0f)) crit[crits++] = csg_bisect(c, true, lo, hi);
        lo = hi;
    }
    crit[crits++] = span;
    float roots[4];
    uint count = 0u;
    for (uint i = 0u; i + 1u < crits; ++i) {
        float flo = csg_quartic(c, crit[i]);
        float fhi = csg_quartic(c, crit[i + 1u]);
        if ((flo < 0.0f) != (fhi < 0.0f) && count < 4u)
            roots[count++] = csg_bisect(c, false, crit[i], crit[i + 1u]);
    }
    // Inside between the first and second root and the third and fourth (the ends of the
    // chord are outside the torus); an unpaired root (a grazing, rounded touch) is dropped.
    vec4 out_iv = none;
    float to_t = 1.0f / len; // t of o + t d for a distance along dn from o
    if (count >= 2u) out_iv = vec4((s0 + roots[0]) * to_t, (s0 + roots[1]) * to_t, CSG_FAR, -CSG_FAR);
    if (count >= 4u) {
        out_iv.z = (s0 + roots[2]) * to_t;
        out_iv.w = (s0 + roots[3]) * to_t;
    }
    return out_iv;
}

// A solid's intervals along the whole line o + t d (its space): x..y, and z..w for a torus;
// an empty one as (CSG_FAR, -CSG_FAR).
INLINE vec4 csg_solid_intervals(uint kind, vec3 par, vec3 o, vec3 d) {
    vec2 iv = vec2(CSG_FAR, -CSG_FAR);
    if (kind == CSG_SPHERE) {
        float a = dot(d, d);
        float b = dot(o, d);
        vec3 perp = o - (b / a) * d;
        float disc = a * (par.x * par.x - dot(perp, perp));
        if (disc >= 0.0f) iv = csg_roots(a, b, dot(o, o) - par.x * par.x, disc);
    } else if (kind == CSG_BOX) {
        iv = vec2(-CSG_FAR, CSG_FAR);
        iv = csg_slab(iv, o.x, d.x, -par.x, par.x);
        iv = csg_slab(iv, o.y, d.y, -par.y, par.y);
        iv = csg_slab(iv, o.z, d.z, -par.z, par.z);
    } else if (kind == CSG_CAPPED_CYLINDER || kind == CSG_CYLINDER) {
        iv = csg_cylinder_xz(o, d, par.x);
        if (kind == CSG_CAPPED_CYLINDER) iv = csg_slab(iv, o.y, d.y, -par.y, par.y);
    } else if (kind == CSG_CONE) {
        iv = csg_cone(o, d, par.x, par.y);
    } else if (kind == CSG_TORUS) {
        return csg_torus(o, d, par.x, par.y);
    }
    if (!(iv.x <= iv.y)) iv = vec2(CSG_FAR, -CSG_FAR);
    return vec4(iv.x, iv.y, CSG_FAR, -CSG_FAR);
}

// A solid's outward normal (not normalised) at a point p of its surface, in its space: that
// of the face whose constraint is the nearest to holding with equality there.
INLINE vec3 csg_solid_normal(uint kind, vec3 par, vec3 p) {
    if (kind == CSG_SPHERE) return p;
    if (kind == CSG_BOX) {
        vec3 q = abs(p) - par;
        if (q.x >= q.y && q.x >= q.z) return vec3(p.x >= 0.0f ? 1.0f : -1.0f, 0.0f, 0.0f);
        if (q.y >= q.z) return vec3(0.0f, p.y >= 0.0f ? 1.0f : -1.0f, 0.0f);
        return vec3(0.0f, 0.0f, p.z >= 0.0f ? 1.0f : -1.0f);
    }
    float rho = length(vec2(p.x, p.z));
    if (kind == CSG_CYLINDER) return vec3(p.x, 0.0f, p.z);
    if (kind == CSG_CAPPED_CYLINDER) {
        if (rho - par.x >= abs(p.y) - par.y) return vec3(p.x, 0.0f, p.z);
        return vec3(0.0f, p.y >= 0.0f ? 1.0f : -1.0f, 0.0f);
    }
    if (kind == CSG_CONE) {
        // Slant: the line through the apex and (r, -h) in the (rho, y) half-plane, outward
        // normal (h, r) / |(h, r)|; base: y = -h, normal -y.
        float r = par.x;
        float h = par.y;
        float slant = (rho * h + p.y * r) / length(vec2(h, r));
        float base = -h - p.y;
        if (base > slant) return vec3(0.0f, -1.0f, 0.0f);
        if (!(rho > 0.0f)) return vec3(0.0f, 1.0f, 0.0f);
        return vec3(h * p.x / rho, r, h * p.z / rho);
    }
    // Torus: from the nearest point of its ring.
    if (!(rho > 0.0f)) return vec3(0.0f, p.y >= 0.0f ? 1.0f : -1.0f, 0.0f);
    return p - vec3(par.x * p.x / rho, 0.0f, par.x * p.z / rho);
}

INLINE uint csg_node_kind(GpuTriangleShading r) { return floatBitsToUint(r.uv.w) & CSG_KIND_MASK; }
INLINE uint csg_node_material(GpuTriangleShading r) {
    return ((floatBitsToUint(r.uv.w) & ~CSG_BITS) >> CSG_MATERIAL_SHIFT);
}

INLINE vec3 csg_to_local_point(GpuTriangleShading r, vec3 p) {
    return vec3(dot(vec3(r.n0_u0), p) + r.n0_u0.w, dot(vec3(r.n1_v0), p) + r.n1_v0.w,
                dot(vec3(r.n2_u1), p) + r.n2_u1.w);
}
INLINE vec3 csg_to_local_vector(GpuTriangleShading r, vec3 d) {
    return vec3(dot(vec3(r.n0_u0), d), dot(vec3(r.n1_v0), d), dot(vec3(r.n2_u1), d));
}

// The tree's value (1: inside) for the solids whose bits are set in `inside` (bit i: the
// i-th solid in postfix order): the postfix program `ops` run on a stack of bits.
INLINE uint csg_evaluate(uint ops[CSG_MAX_NODES], uint count, uint inside) {
    uint stack = 0u;
    uint solid = 0u;
    for (uint i = 0u; i < count; ++i) {
        uint k = ops[i];
        if (k < CSG_UNION) {
            stack = (stack << 1u) | ((inside >> solid) & 1u);
            ++solid;
        } else {
            uint b = stack & 1u;
            uint a = (stack >> 1u) & 1u;
            uint v = k == CSG_UNION ? (a | b) : k == CSG_INTERSECTION ? (a & b) : (a & (1u - b));
            stack = ((stack >> 2u) << 1u) | v;
        }
    }
    return stack & 1u;
}

// The traversal's test of a PRIM_CSG primitive: on a hit in (0, t_max), t and the normal and
// material in u, v (shared/data/sdf_hit.h).
INLINE bool csg_intersect_primitive(GpuPrimitive prim, vec3 origin, vec3 dir, float t_max,
                                    OUT(float) t, OUT(float) u, OUT(float) v) {
    // Its box first.
    vec2 box = vec2(0.0f, t_max);
    vec3 bmin = vec3(prim.p0);
    vec3 bmax = vec3(prim.p1);
    box = csg_slab(box, origin.x, dir.x, bmin.x, bmax.x);
    box = csg_slab(box, origin.y, dir.y, bmin.y, bmax.y);
    box = csg_slab(box, origin.z, dir.z, bmin.z, bmax.z);
    if (!(box.x <= box.y)) return false;
    if (floatBitsToUint(prim.p2.z) == (CSG_SHAPE_IMPLICIT | CSG_BITS)) {
        vec3 n;
        if (!implicit_trace(prim, origin, dir, box.x, box.y, t, n)) return false;
        u = sdf_encode_normal(n);
        v = float(prim_material(prim));
        return true;
    }
    uint first = floatBitsToUint(prim.p2.x) & ~CSG_BITS;
    uint count = min(floatBitsToUint(prim.p2.y) & ~CSG_BITS, CSG_MAX_NODES);
    uint ops[CSG_MAX_NODES];
    uint solid_node[CSG_MAX_SOLIDS];
    float ends[CSG_MAX_ENDS]; // 4 per solid: its intervals' ends beyond the origin, or CSG_FAR
    uint inside = 0u;
    uint solids = 0u;
    for (uint i = 0u; i < count; ++i) {
        GpuTriangleShading r = shading[first + i];
        uint k = csg_node_kind(r);
        ops[i] = k;
        if (k >= CSG_UNION || solids >= CSG_MAX_SOLIDS) continue;
        vec4 iv = csg_solid_intervals(k, vec3(r.uv), csg_to_local_point(r, origin),
                                      csg_to_local_vector(r, dir));
        // Ends at or behind the origin set where the ray starts: inside after an odd number.
        uint behind = 0u;
        for (uint j = 0u; j < 4u; j += 2u) {
            vec2 ab = j == 0u ? vec2(iv.x, iv.y) : vec2(iv.z, iv.w);
            if (!(ab.x <= ab.y)) ab = vec2(CSG_FAR, CSG_FAR); // no interval
            if (ab.x <= 0.0f) {
                ++behind;
                ab.x = CSG_FAR;
            }
            if (ab.y <= 0.0f) {
                ++behind;
                ab.y = CSG_FAR;
            }
            ends[4u * solids + j] = ab.x;
            ends[4u * solids + j + 1u] = ab.y;
        }
        inside |= (behind & 1u) << solids;
        solid_node[solids] = first + i;
        ++solids;
    }
    uint state = csg_evaluate(ops, count, inside);
    float limit = min(t_max, CSG_FAR);
    for (uint step = 0u; step < CSG_MAX_ENDS; ++step) {
        // The next end along the ray.
        float best = CSG_FAR;
        uint at = 0u;
        for (uint j = 0u; j < 4u * solids; ++j) {
            if (ends[j] < best) {
                best = ends[j];
                at = j;
            }
        }
        if (!(best < limit)) return false;
        ends[at] = CSG_FAR;
        uint s = at >> 2u;
        inside ^= 1u << s;
        uint now = csg_evaluate(ops, count, inside);
        if (now == state) continue;
        // The tree's surface: solid s's, facing out of the tree.
        GpuTriangleShading r = shading[solid_node[s]];
        uint k = csg_node_kind(r);
        vec3 p_local = csg_to_local_point(r, origin + best * dir);
        vec3 n_local = csg_solid_normal(k, vec3(r.uv), p_local);
        vec3 n = n_local.x * vec3(r.n0_u0) + n_local.y * vec3(r.n1_v0) + n_local.z * vec3(r.n2_u1);
        float len = length(n);
        n = len > 0.0f ? n / len : -dir;
        // Turned over where the solid's bit (now) and the tree's value differ. (Written as
        // one bit: GCC 12.2 at -O1 and above got the two-bool form, solid_entered !=
        // tree_entered, wrong in engine/cpu/embree_scene.cpp, turning hits over that it
        // should not; clang, GCC -O0 and glslang did not.)
        if ((((inside >> s) ^ now) & 1u) != 0u) n = -n;
        t = best;
        u = sdf_encode_normal(n);
        v = float(csg_node_material(r));
        return true;
    }
    return false;
}
