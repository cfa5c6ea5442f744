// What a hit means for shading: position, geometric normal; and sampling points on
// emissive primitives for next-event estimation.
#ifndef LANTERN_SHARED_SURFACE_H
#define LANTERN_SHARED_SURFACE_H
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"
#include "shared/data/sdf_hit.h"

SHARED_BEGIN

struct SurfacePoint {
    vec3 position;
    vec3 normal; // geometric, unit; for triangles the winding normal, for spheres outward
    vec2 bary;   // triangles: barycentric weights of vertices 1 and 2; SDF objects and CSG
                 // shapes: the hit's (u, v), which carry its normal and material
                 // (shared/data/sdf_hit.h)
};

INLINE SurfacePoint surface_point(GpuPrimitive p, vec3 origin, vec3 dir, float t, float u,
                                  float v) {
    SurfacePoint s;
    if (prim_kind(p) == PRIM_SPHERE) {
        vec3 center = vec3(p.p0);
        float radius = p.p1.x;
        s.normal = normalize(origin + t * dir - center);
        // Re-project onto the sphere: more precise than the ray's point for offsetting.
        s.position = center + radius * s.normal;
        s.bary = vec2(0.0f);
    } else if (prim_hit_carries_surface(p)) {
        s.position = origin + t * dir;
        s.normal = sdf_decode_normal(u);
        s.bary = vec2(u, v);
    } else {
        vec3 v0 = vec3(p.p0);
        vec3 v1 = vec3(p.p1);
        vec3 v2 = vec3(p.p2);
        s.position = (1.0f - u - v) * v0 + u * v1 + v * v2;
        s.normal = normalize(cross(v1 - v0, v2 - v0));
        s.bary = vec2(u, v);
    }
    return s;
}

// SDF objects, CSG shapes and instances (whose triangles are placed as emitters of their
// own) have no area here: they are never emitters for next-event estimation.
INLINE float primitive_area(GpuPrimitive p) {
    if (prim_hit_carries_surface(p) || prim_kind(p) == PRIM_INSTANCE) return 0.0f;
    if (prim_kind(p) == PRIM_SPHERE) return 4.0f * PI * p.p1.x * p.p1.x;
    return 0.5f * length(cross(vec3(p.p1) - vec3(p.p0), vec3(p.p2) - vec3(p.p0)));
}

// A uniformly distributed point on the primitive's surface (pdf = 1 / area).
INLINE SurfacePoint sample_primitive(GpuPrimitive p, vec2 u) {
    SurfacePoint s;
    if (prim_kind(p) == PRIM_SPHERE) {
        s.normal = sample_uniform_sphere(u);
        s.position = vec3(p.p0) + p.p1.x * s.normal;
        s.bary = vec2(0.0f);
    } else {
        vec2 b = sample_triangle_barycentrics(u);
        vec3 v0 = vec3(p.p0);
        vec3 v1 = vec3(p.p1);
        vec3 v2 = vec3(p.p2);
        s.position = (1.0f - b.x - b.y) * v0 + b.x * v1 + b.y * v2;
        s.normal = normalize(cross(v1 - v0, v2 - v0));
        s.bary = b;
    }
    return s;
}

// Radiance leaving an emissive surface towards a viewer in direction `to_viewer`.
INLINE vec3 emitted_radiance(GpuMaterial m, vec3 normal, vec3 to_viewer) {
    float c = dot(normal, to_viewer);
    bool two_sided = m.emission.w != 0.0f;
    if (c > 0.0f || (two_sided && c < 0.0f)) return vec3(m.emission);
    return vec3(0.0f);
}

// Offsets a ray origin off a surface along the side it leaves from, by an amount relative
// to the coordinates' magnitude (scenes come in millimetres and in metres).
INLINE vec3 offset_origin(vec3 p, vec3 n_towards) {
    float scale = 1.0f + max(max(abs(p.x), abs(p.y)), abs(p.z));
    return p + n_towards * (2e-5f * scale);
}

SHARED_END
#endif
