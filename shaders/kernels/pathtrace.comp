// pathtrace: adds `sample_count` samples per pixel of one tile to the accumulation buffer
// (exact sums of radiance R, G, B and the number of samples) and the AOV sums (albedo,
// camera-ray sphere-tracing steps; normal, depth): shared/data/path_sums.h.
// Inputs: the scene buffers (BVH, primitives, materials, emitters, punctual lights,
// textures, triangle shading, environment tables, frame parameters). Parameters (push
// constants): the tile origin, the sample range, and the rectangle the accumulation
// buffers hold. One invocation per pixel; the
// integrator (path tracing or Whitted, by frame.integrator) is shared/integrators/path_integrator.h.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/data/bindings.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = PATHTRACE_GROUP_X, local_size_y = PATHTRACE_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_ACCUM) buffer AccumBuffer { i64vec2 accum[]; };
layout(std430, binding = BINDING_AOV) buffer AovBuffer { i64vec2 aov[]; };
layout(push_constant) uniform PushConstants { PassParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height || !accum_contains(pass.accum, x, y)) return;
    // Radiance sums in registers; the AOV sums in the buffer, sample by sample, which keeps
    // 16 fewer 64-bit values live across the path (lavapipe compiled the kernel 30 % slower
    // with them in registers). Integer sums do not care in which order they are added.
    uint pixel = accum_index(pass.accum, x, y);
    const uint aovs = PATH_SUM_CHANNELS - PATH_SUM_BEAUTY;
    i64vec2 radiance[3];
    for (uint k = 0u; k < 3u; ++k) radiance[k] = accum[PATH_SUM_BEAUTY * pixel + k];
    for (uint s = pass.sample_begin; s < pass.sample_begin + pass.sample_count; ++s) {
        FirstHit first;
        vec3 c = pixel_sample(x, y, s, first);
        for (uint k = 0u; k < 3u; ++k) exact_accumulate(radiance[k], c[k]);
        for (uint k = 0u; k < aovs; ++k)
            exact_accumulate(aov[aovs * pixel + k], aov_channel(first, PATH_SUM_BEAUTY + k));
    }
    for (uint k = 0u; k < 3u; ++k) accum[PATH_SUM_BEAUTY * pixel + k] = radiance[k];
    accum[PATH_SUM_BEAUTY * pixel + PATH_SUM_COUNT] =
        exact_add(accum[PATH_SUM_BEAUTY * pixel + PATH_SUM_COUNT], exact_from_count(pass.sample_count));
}
