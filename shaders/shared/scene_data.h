// Every struct the GPU reads, built from 16-byte words (std430 and C++ agree on them),
// with its byte size here and a static_assert in C++.
#ifndef LANTERN_SHARED_SCENE_DATA_H
#define LANTERN_SHARED_SCENE_DATA_H
#include "shared/prelude.h"

SHARED_BEGIN

const uint PRIM_TRIANGLE = 0u;
const uint PRIM_SPHERE = 1u;

const uint MATERIAL_DIFFUSE = 0u;

// 48 bytes. Triangle: p0..p2 are its vertices. Sphere: p0 = centre, p1.x = radius.
// p0.w = kind (PRIM_*), p1.w = material index, p2.w = global primitive id (the index in
// the scene's flattened primitive list, the same for every backend), all as uint bits.
struct GpuPrimitive {
    vec4 p0;
    vec4 p1;
    vec4 p2;
};
STATIC_ASSERT_SIZE(GpuPrimitive, 48);

// 32 bytes. albedo.w = type (MATERIAL_*) as uint bits; emission.w = 1 if it emits from
// both sides, else 0 (front side only: the triangle's winding normal, the sphere's outside).
struct GpuMaterial {
    vec4 albedo;
    vec4 emission;
};
STATIC_ASSERT_SIZE(GpuMaterial, 32);

// 64 bytes. An emissive primitive for next-event estimation, with a copy of its geometry
// (backends order their primitive arrays differently). info.x = area, info.y = probability
// of picking it, info.z = cumulative probability up to and including it.
struct GpuEmitter {
    GpuPrimitive prim;
    vec4 info;
};
STATIC_ASSERT_SIZE(GpuEmitter, 64);

// 32 bytes. intensity in W/sr.
struct GpuPointLight {
    vec4 position;
    vec4 intensity;
};
STATIC_ASSERT_SIZE(GpuPointLight, 32);

// 112 bytes: what a kernel needs to know about the frame.
struct FrameParams {
    vec4 camera_position;  // w: distance to the viewing plane (half-height 1)
    vec4 camera_direction; // unit; w: thin-lens aperture radius
    vec4 camera_up;        // unit, orthogonal to direction; w: focus distance
    vec4 camera_side;      // unit, normalize(cross(direction, up)) as in the notes
    vec4 background;       // radiance of escaping rays
    uint width;
    uint height;
    uint seed;
    uint max_depth;
    uint emitter_count;
    uint point_light_count;
    uint primitive_count;
    uint pad0;
};
STATIC_ASSERT_SIZE(FrameParams, 112);

// 16 bytes of push constants per dispatch of the path tracer: a tile of the image and a
// range of sample indices.
struct PassParams {
    uint tile_x;
    uint tile_y;
    uint sample_begin;
    uint sample_count;
};
STATIC_ASSERT_SIZE(PassParams, 16);

// 32 bytes. A ray of a batch (ray-query kernels, tests, benchmark). Directions are unit.
struct GpuRay {
    vec4 origin_tmin;
    vec4 direction_tmax;
};
STATIC_ASSERT_SIZE(GpuRay, 32);

// 16 bytes. prim = global primitive id or INVALID_ID for a miss; (u, v) = barycentric
// weights of vertices 1 and 2 (Embree's convention).
struct GpuHit {
    float t;
    uint prim;
    float u;
    float v;
};
STATIC_ASSERT_SIZE(GpuHit, 16);

// 16 bytes of push constants for a batch of rays.
struct RayBatchParams {
    uint ray_begin;
    uint ray_count;
    uint any_hit; // 1: stop at the first hit (shadow rays)
    uint pad0;
};
STATIC_ASSERT_SIZE(RayBatchParams, 16);

INLINE uint prim_kind(GpuPrimitive p) { return floatBitsToUint(p.p0.w); }
INLINE uint prim_material(GpuPrimitive p) { return floatBitsToUint(p.p1.w); }
INLINE uint prim_global_id(GpuPrimitive p) { return floatBitsToUint(p.p2.w); }

SHARED_END
#endif
