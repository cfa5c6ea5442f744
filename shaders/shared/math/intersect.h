// Ray–primitive intersection, shared by the GPU traversal, the Embree reference (spheres are
// Embree user geometry calling these functions) and the unit tests.
#ifndef LANTERN_SHARED_INTERSECT_H
#define LANTERN_SHARED_INTERSECT_H
#include "shared/math/constants.h"
#include "shared/data/scene_data.h"

SHARED_BEGIN

INLINE uint max_dimension(vec3 v) {
    return (v.x > v.y) ? ((v.x > v.z) ? 0u : 2u) : ((v.y > v.z) ? 1u : 2u);
}

// Watertight ray–triangle intersection (Woop, Benthin and Wald, JCGT 2013): the vertices
// are sheared into a space where the ray is the +z axis, and the 2D edge functions there
// are evaluated identically for the two triangles sharing an edge, so no ray slips through.
// Accepts hits with 0 < t < t_max; (u, v) are the weights of v1 and v2.
INLINE bool intersect_triangle(vec3 origin, vec3 dir, vec3 v0, vec3 v1, vec3 v2, float t_max,
                               OUT(float) t, OUT(float) u, OUT(float) v) {
    uint kz = max_dimension(abs(dir));
    uint kx = (kz + 1u) % 3u;
    uint ky = (kx + 1u) % 3u;
    if (dir[kz] < 0.0f) {
        uint tmp = kx;
        kx = ky;
        ky = tmp;
    }
    float sz = 1.0f / dir[kz];
    float sx = dir[kx] * sz;
    float sy = dir[ky] * sz;
    vec3 a = v0 - origin;
    vec3 b = v1 - origin;
    vec3 c = v2 - origin;
    float ax = a[kx] - sx * a[kz];
    float ay = a[ky] - sy * a[kz];
    float bx = b[kx] - sx * b[kz];
    float by = b[ky] - sy * b[kz];
    float cx = c[kx] - sx * c[kz];
    float cy = c[ky] - sy * c[kz];
    float e0 = cx * by - cy * bx; // weight of v0
    float e1 = ax * cy - ay * cx; // weight of v1
    float e2 = bx * ay - by * ax; // weight of v2
    if ((e0 < 0.0f || e1 < 0.0f || e2 < 0.0f) && (e0 > 0.0f || e1 > 0.0f || e2 > 0.0f))
        return false;
    float det = e0 + e1 + e2;
    if (det == 0.0f) return false;
    float az = sz * a[kz];
    float bz = sz * b[kz];
    float cz = sz * c[kz];
    float inv_det = 1.0f / det;
    float tt = (e0 * az + e1 * bz + e2 * cz) * inv_det;
    if (!(tt > 0.0f && tt < t_max)) return false;
    t = tt;
    u = e1 * inv_det;
    v = e2 * inv_det;
    return true;
}

// The notes' traceSphere, with the discriminant computed as r² − |oc − (oc·d)d|² (more
// precise far from the sphere than b² − c). `dir` must be unit length. Returns the nearest
// root in (0, t_max).
INLINE bool intersect_sphere(vec3 origin, vec3 dir, vec3 center, float radius, float t_max,
                             OUT(float) t) {
    vec3 oc = origin - center;
    float b = dot(oc, dir);
    vec3 perpendicular = oc - b * dir;
    float disc = radius * radius - dot(perpendicular, perpendicular);
    if (disc < 0.0f) return false;
    float root = sqrt(disc);
    // Pick the root that avoids cancellation, then get the other from the product c / q.
    float c = dot(oc, oc) - radius * radius;
    float q = (b > 0.0f) ? -(b + root) : -(b - root);
    float t0 = c / q;
    float t1 = q;
    if (q == 0.0f) t0 = 0.0f;
    float t_near = min(t0, t1);
    float t_far = max(t0, t1);
    if (t_near > 0.0f && t_near < t_max) {
        t = t_near;
        return true;
    }
    if (t_far > 0.0f && t_far < t_max) {
        t = t_far;
        return true;
    }
    return false;
}

// 1 / d with zero components replaced by a huge finite value of the same sign, so that the
// slab test never computes 0 · inf.
INLINE vec3 safe_inverse(vec3 d) {
    const float tiny = 1e-30f;
    vec3 r;
    r.x = 1.0f / (abs(d.x) > tiny ? d.x : (d.x >= 0.0f ? tiny : -tiny));
    r.y = 1.0f / (abs(d.y) > tiny ? d.y : (d.y >= 0.0f ? tiny : -tiny));
    r.z = 1.0f / (abs(d.z) > tiny ? d.z : (d.z >= 0.0f ? tiny : -tiny));
    return r;
}

// Slab test; `t_entry` is where the ray enters the box (clamped to 0). The far distance is
// widened by 2 ulp-ish (Ize 2013) so that flat and tight boxes are not missed by rounding.
INLINE bool intersect_box(vec3 bmin, vec3 bmax, vec3 origin, vec3 inv_dir, float t_max,
                          OUT(float) t_entry) {
    vec3 t0 = (bmin - origin) * inv_dir;
    vec3 t1 = (bmax - origin) * inv_dir;
    vec3 tn = min(t0, t1);
    vec3 tf = max(t0, t1);
    float enter = max(max(tn.x, tn.y), max(tn.z, 0.0f));
    float leave = min(min(tf.x, tf.y), min(tf.z, t_max)) * 1.00000024f;
    t_entry = enter;
    return enter <= leave;
}

// Closest-hit test of one primitive; on a hit updates t (and u, v) and returns true.
INLINE bool intersect_primitive(GpuPrimitive p, vec3 origin, vec3 dir, float t_max,
                                OUT(float) t, OUT(float) u, OUT(float) v) {
    if (prim_kind(p) == PRIM_SPHERE) {
        u = 0.0f;
        v = 0.0f;
        return intersect_sphere(origin, dir, vec3(p.p0), p.p1.x, t_max, t);
    }
    // SDF objects are marched by the traversals of kernels that compile the scene's SDF
    // functions (common/bvh*_traverse.glsl); anything else never hits them.
    if (prim_kind(p) != PRIM_TRIANGLE) return false;
    return intersect_triangle(origin, dir, vec3(p.p0), vec3(p.p1), vec3(p.p2), t_max, t, u, v);
}

SHARED_END
#endif
