// Every struct the GPU reads, built from 16-byte words (std430 and C++ agree on them),
// with its byte size here and a static_assert in C++.
#ifndef LANTERN_SHARED_SCENE_DATA_H
#define LANTERN_SHARED_SCENE_DATA_H
#include "shared/math/prelude.h"
#include "shared/data/accum_window.h"

SHARED_BEGIN

const uint PRIM_TRIANGLE = 0u;
const uint PRIM_SPHERE = 1u;
const uint PRIM_SDF = 2u; // an SDF object (engine/sdf), marched by shared/integrators/sphere_trace.h
const uint PRIM_INSTANCE = 3u; // an instance of a mesh (shared/integrators/instance.h)
const uint PRIM_CSG = 4u; // a CSG shape, traced by ray intervals (shared/integrators/csg.h)

// CSG node kinds (shared/integrators/csg.h): solids, then the operations.
const uint CSG_SPHERE = 0u;          // radius x
const uint CSG_BOX = 1u;             // half sizes xyz
const uint CSG_CAPPED_CYLINDER = 2u; // radius x, half height y, along y
const uint CSG_CYLINDER = 3u;        // radius x, infinite along y
const uint CSG_CONE = 4u;            // base radius x, height y: apex at 0, base at y = -height
const uint CSG_TORUS = 5u;           // ring radius x, tube radius y, in the xz plane
const uint CSG_UNION = 8u;
const uint CSG_INTERSECTION = 9u;
const uint CSG_DIFFERENCE = 10u;
const uint CSG_KIND_MASK = 255u;
const uint CSG_MATERIAL_SHIFT = 8u;
const uint CSG_MAX_MATERIAL = 2097151u; // 21 bits
// Set in every uint that a CSG shape keeps among floats (its node words, its primitive's
// record index and count), so that the bits always form a normal float: a denormal one
// (a small uint's bits) can be flushed to zero by whatever float code moves it, and the GPU
// and Embree (which runs with denormals flushed) did so in different places.
const uint CSG_BITS = 0x40000000u;
// p2.z of a PRIM_CSG primitive (uint bits | CSG_BITS; 0.0 is a tree too): a tree of solids, or
// an implicit surface traced directly (shared/geometry/implicit_trace.h).
const uint CSG_SHAPE_TREE = 0u;
const uint CSG_SHAPE_IMPLICIT = 1u;
const uint CSG_MAX_SOLIDS = 16u; // per shape (the ray's inside bits, and its ends on the stack)
const uint CSG_MAX_NODES = 31u;  // 2 CSG_MAX_SOLIDS - 1: binary operations over the solids
const uint CSG_MAX_ENDS = 64u;   // 4 per solid (a torus has two intervals)
const uint CSG_BISECTIONS = 26u; // halvings per torus root (its chord over 2^26)
const float CSG_FAR = 3.0e38f;   // no end: beyond every ray

// A triangle whose material is alpha-tested (glTF alphaMode MASK or BLEND) has this bit set
// beside its kind in p0.w: the traversals test its alpha (alpha_passes in
// shared/integrators/texture_eval.h) before they accept a hit.
const uint PRIM_ALPHA_TESTED = 16u;
// A triangle of an instanced mesh placed in the world for shading (trace_surface) has its
// instance's global id + 1 in the bits of p0.w from here up (0: not placed by an instance).
const uint PRIM_INSTANCE_SHIFT = 5u;

// 48 bytes. Triangle: p0..p2 are its vertices. Sphere: p0 = centre, p1.x = radius. SDF
// object: p0, p1 = its world box, p2.x = object index bits (p1.w: the object's material).
// CSG shape: p0, p1 = its world box, p2.x, p2.y = its first node record in the shading
// array and their count (uint bits; shared/integrators/csg.h), p1.w: the shape's material.
// Instance: p1.xyz, p2.xyz = its world box, p0.x = the root node of its mesh's BVH in the
// layout's nodes (uint bits; set by the layout), p0.y = its mesh's index among the instanced
// meshes (bits), p1.w = 0; its shading record holds its transforms (instance.h).
// p0.w = kind (PRIM_*, with PRIM_ALPHA_TESTED), p1.w = material index, p2.w = global
// primitive id (the index in the scene's flattened primitive list, the same for every
// backend), all as uint bits.
struct GpuPrimitive {
    vec4 p0;
    vec4 p1;
    vec4 p2;
};
STATIC_ASSERT_SIZE(GpuPrimitive, 48);

// Material types (GpuMaterial.base_color.w). Every one is evaluated and sampled by
// shared/math/bsdf.h on both backends.
const uint MATERIAL_DIFFUSE = 0u;     // Lambertian
const uint MATERIAL_PHONG = 1u;       // energy-normalised Phong: kd/pi + ks (n+2)/(2 pi) cos^n
const uint MATERIAL_METAL_ROUGH = 2u; // glTF metallic-roughness: GGX specular over diffuse;
                                      // anisotropic when anisotropy != 0
const uint MATERIAL_MIRROR = 3u;      // perfect specular reflection
const uint MATERIAL_GLASS = 4u;       // dielectric: smooth (roughness 0) or rough GGX
const uint MATERIAL_GOOCH = 5u;       // the notes' warm/cool non-photorealistic shading

const uint NO_TEXTURE = 0xffffffffu;

// Alpha modes (GpuMaterial.alpha.z bits), glTF's alphaMode.
const uint ALPHA_OPAQUE = 0u;
const uint ALPHA_MASK = 1u;  // a cut-out: surface where alpha >= the cutoff, else nothing
const uint ALPHA_BLEND = 2u; // stochastic transparency: a hit is kept with probability alpha

// 240 bytes.
struct GpuMaterial {
    vec4 base_color;     // rgb: albedo / base colour / glass tint; w: type (MATERIAL_*) bits
    vec4 emission;       // rgb: emitted radiance; w: 1 if it emits from both sides, else 0
    vec4 params;         // x: roughness (perceptual, alpha = r^2), y: metallic, z: ior,
                         // w: transmission (0..1, glTF KHR_materials_transmission)
    vec4 params2;        // x: anisotropy (-1..1), y: Phong exponent n, z: Phong ks weight,
                         // w: normal-map scale
    vec4 specular_color; // rgb: Phong specular colour, or metal_rough's KHR_materials_specular
                         // colour; w: metal_rough's specular factor
    vec4 gooch_cool;     // rgb: cool colour; w: alpha (DiffuseCool)
    vec4 gooch_warm;     // rgb: warm colour; w: beta (DiffuseWarm)
    vec4 textures;       // uint bits: x base colour, y metallic-roughness (glTF: G rough,
                         // B metal), z normal map, w emission; NO_TEXTURE when absent
    vec4 alpha;          // x: alpha factor (times the base colour texture's and the vertex
                         // colour's alpha), y: MASK cutoff, z: mode (ALPHA_*) bits; w: unused
    vec4 volume;         // glass: rgb the attenuation coefficient sigma (per unit length)
                         // inside the object (0: none); w: unused
    vec4 coat;           // metal_rough: x clearcoat factor, y clearcoat roughness, z the coat
                         // normal map's scale; w: unused
    vec4 sheen;          // metal_rough: rgb sheen colour, w sheen roughness
    vec4 layer_textures; // uint bits, metal_rough: x clearcoat (R), y clearcoat roughness (G),
                         // z the coat's normal map, w specular factor (A); NO_TEXTURE when absent
    vec4 layer_textures2; // uint bits, metal_rough: x specular colour (rgb), y sheen colour
                          // (rgb), z sheen roughness (A); w: unused
    vec4 coat_normal;    // zero as stored. The shading point's material (path_integrator.h)
                         // holds the coat's world-space shading normal in xyz, with w 1.
};
STATIC_ASSERT_SIZE(GpuMaterial, 240);

// Texture kinds (GpuTexture.info.x).
const uint TEXTURE_IMAGE = 0u;   // texels[offset ..] width × height, bilinear, repeat
const uint TEXTURE_BRICK = 1u;   // the notes' brick pattern on (u, v)
const uint TEXTURE_PERLIN = 2u;  // Perlin gradient noise of the world position, octaves
const uint TEXTURE_WOOD = 3u;    // the notes' wood rings (x² + z² + noise) mod 1
const uint TEXTURE_CHECKER = 4u; // checkerboard on (u, v)
const uint TEXTURE_VORONOI = 5u; // cellular noise of the world position (shared/math/voronoi.h)

// Image samplers: wrap modes per axis (bits 0-1 u, 2-3 v), the filter bit, the uv set bit
// and the mip level count, in GpuTexture.color_b.z (uint bits) of an image.
const uint TEXTURE_WRAP_REPEAT = 0u;
const uint TEXTURE_WRAP_CLAMP = 1u;
const uint TEXTURE_WRAP_MIRROR = 2u;
const uint TEXTURE_SAMPLER_NEAREST = 16u;
const uint TEXTURE_SAMPLER_UV1 = 32u; // read with the second texture coordinates (TEXCOORD_1)
// Bits 8-12: the number of mip levels after level 0 (shared/integrators/texture_eval.h
// mip_level gives their sizes and places).
const uint TEXTURE_SAMPLER_LEVELS_SHIFT = 8u;

// 48 bytes.
struct GpuTexture {
    vec4 info;    // uint bits: x kind, y first texel (of level 0; its mip levels follow), z width,
                  // w height
    vec4 color_a; // procedural: rgb first colour (brick, early wood, noise low), w scale
                  // (frequency). Image: the uv transform's 2x2 matrix, column-major
    vec4 color_b; // procedural: rgb second colour (mortar, late wood, noise high), w parameter
                  // (brick: mortar width; perlin/wood: octaves). Image: xy the uv offset,
                  // z (uint bits) wrap and filter (TEXTURE_WRAP_*, TEXTURE_SAMPLER_NEAREST),
                  // w 1 if sRGB-decoded
};
STATIC_ASSERT_SIZE(GpuTexture, 48);

// 64 bytes, one per primitive, indexed by global id: what triangles carry beyond their
// positions. flags (SHADING_*): bit 0: has vertex normals; bit 1: has texture coordinates;
// bit 2: has extras, two more records of this array at index flags >> SHADING_EXTRAS_SHIFT
// (after every primitive's) that hold the vertex colours (RGBA) and second texture
// coordinates: c0, c1, c2, (u0, v0, u1, v1) of TEXCOORD_1, then (u2, v2, 0, 0) and 12 unused
// floats. A mesh without colours has white ones; without TEXCOORD_1, its TEXCOORD_0.
const uint SHADING_NORMALS = 1u;
const uint SHADING_UVS = 2u;
const uint SHADING_EXTRAS = 4u;
const uint SHADING_EXTRAS_SHIFT = 4u;
struct GpuTriangleShading {
    vec4 n0_u0; // xyz: vertex 0 normal; w: u of vertex 0
    vec4 n1_v0; // xyz: vertex 1 normal; w: v of vertex 0
    vec4 n2_u1; // xyz: vertex 2 normal; w: u of vertex 1
    vec4 uv;    // x: v1, y: u2, z: v2, w: flags (uint bits)
};
STATIC_ASSERT_SIZE(GpuTriangleShading, 64);

// 64 bytes. An emissive primitive for next-event estimation, with a copy of its geometry
// (backends order their primitive arrays differently). info.x = area, info.y = probability
// of picking it, info.z = cumulative probability up to and including it.
struct GpuEmitter {
    GpuPrimitive prim;
    vec4 info;
};
STATIC_ASSERT_SIZE(GpuEmitter, 64);

// Punctual light types (GpuPointLight.position.w).
const uint LIGHT_POINT = 0u;
const uint LIGHT_SPOT = 1u;
const uint LIGHT_DIRECTIONAL = 2u;

// 48 bytes. A punctual light: point, spot or directional.
struct GpuPointLight {
    vec4 position;  // xyz: position (unused for directional); w: type (LIGHT_*) bits
    vec4 intensity; // rgb: W/sr (point, spot) or irradiance W/m² (directional);
                    // w: spot exponent m of the notes' (L·S)^m falloff (0: none)
    vec4 direction; // xyz: unit spot axis, or the direction a directional light travels;
                    // w: cosine of a hard cone's half-angle (-1: no hard cone)
};
STATIC_ASSERT_SIZE(GpuPointLight, 48);

// Integrators a kernel may run (FrameParams.integrator).
const uint INTEGRATOR_PATH = 0u;
const uint INTEGRATOR_WHITTED = 1u;
const uint INTEGRATOR_SDF_STEPS = 2u; // the notes' step-count view of the camera rays
// The Whitted integrator's ray stack holds at most this many rays (beyond, a ray that does
// not fit is dropped): shared/integrators/path_integrator.h.
const uint WHITTED_STACK = 16u;

// 160 bytes: what a kernel needs to know about the frame.
struct FrameParams {
    vec4 camera_position;  // w: distance to the viewing plane (half-height 1)
    vec4 camera_direction; // unit; w: thin-lens aperture radius
    vec4 camera_up;        // unit, orthogonal to direction; w: focus distance
    vec4 camera_side;      // unit, normalize(cross(direction, up)) as in the notes
    vec4 background;       // rgb: radiance of escaping rays (constant environment);
                           // w: Whitted ambient term strength
    vec4 environment;      // x: environment texture id bits (NO_TEXTURE: constant),
                           // y: intensity scale, z: env-map CDF width bits, w: height bits
    uint width;
    uint height;
    uint seed;
    uint max_depth;
    uint emitter_count;
    uint point_light_count;
    uint primitive_count;
    uint integrator;
    vec4 lights; // x: total emitter power (sum of area × luminance of emission, the
                 // normaliser of the emitter pick probability); y: reach of the Whitted
                 // ambient's occlusion rays (shared/integrators/ao.h; 0: unoccluded); zw: unused
    vec4 sdf;    // Whitted with SDF objects: x: the notes' soft-shadow k (0: hard shadows),
                 // y: 1 for the improved penumbra estimate, z: reach of the SDF ambient
                 // occlusion (0: the ray-traced one); w: unused
};
STATIC_ASSERT_SIZE(FrameParams, 160);

// 32 bytes of push constants per dispatch of the path tracer: a tile of the image, a range
// of sample indices, and the pixels its accumulation buffers hold.
struct PassParams {
    uint tile_x;
    uint tile_y;
    uint sample_begin;
    uint sample_count;
    AccumWindow accum;
};
STATIC_ASSERT_SIZE(PassParams, 32);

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

INLINE uint prim_kind(GpuPrimitive p) { return floatBitsToUint(p.p0.w) & 15u; }
// The global id + 1 of the instance that placed a triangle in the world; 0: none.
INLINE uint prim_instance(GpuPrimitive p) { return floatBitsToUint(p.p0.w) >> PRIM_INSTANCE_SHIFT; }
INLINE bool prim_alpha_tested(GpuPrimitive p) {
    return (floatBitsToUint(p.p0.w) & PRIM_ALPHA_TESTED) != 0u;
}
INLINE uint prim_material(GpuPrimitive p) { return floatBitsToUint(p.p1.w); }
INLINE uint prim_global_id(GpuPrimitive p) { return floatBitsToUint(p.p2.w); }
// SDF objects and CSG shapes: their hits carry the normal and the material in (u, v)
// (shared/data/sdf_hit.h), and they have no parametrisation of their own.
INLINE bool prim_hit_carries_surface(GpuPrimitive p) {
    return prim_kind(p) == PRIM_SDF || prim_kind(p) == PRIM_CSG;
}

SHARED_END
#endif
