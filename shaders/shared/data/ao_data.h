// Ambient occlusion's GPU data and pure helpers, shared by kernels/gbuffer, ssao, ssao_blur
// and rtao and by their host drivers (engine/gpu/ao, engine/cpu/ao): the G-buffer texel,
// the per-dispatch parameters, the random-number dimensions of AO rays, the camera's
// inverse projection and the SSAO sample kernel.
#ifndef LANTERN_SHARED_AO_DATA_H
#define LANTERN_SHARED_AO_DATA_H
#include "shared/math/rng.h"
#include "shared/math/sampling.h"
#include "shared/data/scene_data.h"

// Bindings of the AO kernels, after the scene's (shared/data/bindings.h). Every AO pipeline
// declares all of them, so one set of buffers serves the four kernels.
#define BINDING_GBUFFER 10  // GpuGBufferTexel per pixel
#define BINDING_AO_ACCUM 11 // vec4 per pixel: ray-traced AO (rays that escaped, rays cast)
#define BINDING_SSAO_RAW 12 // float per pixel: SSAO before the blur
#define BINDING_SSAO 13     // float per pixel: SSAO after the blur
#define AO_BINDING_COUNT 14
#define AO_GROUP_X 8
#define AO_GROUP_Y 8

SHARED_BEGIN

// 48 bytes. What the camera ray through a pixel's centre hits; a miss has depth 0.
struct GpuGBufferTexel {
    vec4 position_depth; // xyz: world position; w: distance along the camera ray
    vec4 normal;         // xyz: unit shading normal turned towards the camera;
                         // w: global primitive id bits (INVALID_ID on a miss)
    vec4 albedo;         // rgb: reflectance at the hit; w: unused
};
STATIC_ASSERT_SIZE(GpuGBufferTexel, 48);

// 48 bytes of push constants for every AO dispatch: a tile of the image, a range of sample
// indices (ray-traced AO) and the settings (render/ao_settings.h resolves them).
struct AoPassParams {
    uint tile_x;
    uint tile_y;
    uint sample_begin;
    uint sample_count;
    uint samples; // SSAO kernel size; ray-traced AO rays per pixel sample
    uint blur;    // SSAO blur radius in pixels (0: a copy)
    uint pad0;
    uint pad1;
    float radius;       // SSAO hemisphere radius (scene units)
    float bias;         // SSAO depth bias (scene units)
    float max_distance; // ray-traced AO: reach of the occlusion rays
    float pad2;
};
STATIC_ASSERT_SIZE(AoPassParams, 48);

// SSAO's per-pixel kernel rotation draws from this dimension (the AO rays' dimensions are
// in shared/integrators/ao.h).
const uint AO_DIM_ROTATION = 0x3fffffffu;

// Depth of world point q along the camera's axis (<= 0: at or behind the eye).
INLINE float view_depth(FrameParams frame, vec3 q) {
    return dot(q - vec3(frame.camera_position), vec3(frame.camera_direction));
}

// The inverse of camera_ray's pinhole projection (shared/math/camera.h): the film position, in
// pixels from the top-left corner, where world point q appears. Only for view_depth > 0.
INLINE vec2 project_to_film(FrameParams frame, vec3 q) {
    vec3 v = q - vec3(frame.camera_position);
    float z = dot(v, vec3(frame.camera_direction));
    float plane = frame.camera_position.w;
    float w = float(frame.width);
    float h = float(frame.height);
    float px = plane * dot(v, vec3(frame.camera_side)) / z; // on the viewing plane
    float py = plane * dot(v, vec3(frame.camera_up)) / z;
    return vec2(0.5f * w * (px * h / w + 1.0f), 0.5f * h * (1.0f - py));
}

// Sample k of an n-point SSAO kernel in the unit hemisphere about +z: cosine-distributed
// directions (a Hammersley set, like the rays of the A_p estimate), at lengths spread over
// the outer half of the radius: a point near the end of a ray's reach that lies behind the
// visible surface stands for a ray blocked within it, which is what A_p counts (shorter
// kernels, denser near the centre, underestimate A_p's occlusion: measured on the Cornell
// box, mean error 0.087 against 0.065 with these).
INLINE vec3 ssao_kernel_sample(uint k, uint n) {
    vec2 u = vec2((float(k) + 0.5f) / float(n), bits_to_unit_float(bitfieldReverse(k)));
    vec3 d = sample_cosine_hemisphere(u);
    float s = fract(0.618034f * float(k) + 0.5f);
    return d * mix(0.5f, 1.0f, s);
}

// How much an occluder counts, from how much nearer the camera it is than the centre point
// (dz): fully within the radius, fading to nothing at twice it — the notes' range check,
// which ignores much nearer geometry as a separate object in front.
INLINE float ssao_falloff(float dz, float radius) {
    return clamp(2.0f - abs(dz) / radius, 0.0f, 1.0f);
}

SHARED_END
#endif
