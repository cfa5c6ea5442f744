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
    PathSums sums;
    pixel_samples(x, y, pass.sample_begin, pass.sample_count, sums);
    uint pixel = accum_index(pass.accum, x, y);
    for (uint c = 0u; c < PATH_SUM_BEAUTY; ++c)
        accum[PATH_SUM_BEAUTY * pixel + c] = exact_add(accum[PATH_SUM_BEAUTY * pixel + c], sums.c[c]);
    const uint aovs = PATH_SUM_CHANNELS - PATH_SUM_BEAUTY;
    for (uint c = 0u; c < aovs; ++c)
        aov[aovs * pixel + c] = exact_add(aov[aovs * pixel + c], sums.c[PATH_SUM_BEAUTY + c]);
}
