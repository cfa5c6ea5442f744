// pathtrace: adds `sample_count` samples per pixel of one tile to the accumulation buffer
// (rgb = sum of radiance, w = number of samples) and the AOV sums (albedo, camera-ray
// sphere-tracing steps; normal, depth).
// Inputs: the scene buffers (BVH, primitives, materials, emitters, punctual lights,
// textures, triangle shading, environment tables, frame parameters). Parameters (push
// constants): the tile origin, the sample range, and the rectangle the accumulation
// buffers hold. One invocation per pixel; the
// integrator (path tracing or Whitted, by frame.integrator) is shared/integrators/path_integrator.h.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/bindings.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = PATHTRACE_GROUP_X, local_size_y = PATHTRACE_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_ACCUM) buffer AccumBuffer { vec4 accum[]; };
layout(std430, binding = BINDING_AOV) buffer AovBuffer { vec4 aov[]; };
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
    vec3 radiance;
    vec4 albedo_steps;
    vec4 normal_depth;
    pixel_samples(x, y, pass.sample_begin, pass.sample_count, radiance, albedo_steps, normal_depth);
    uint pixel = accum_index(pass.accum, x, y);
    accum[pixel] += vec4(radiance, float(pass.sample_count));
    aov[2u * pixel] += albedo_steps;
    aov[2u * pixel + 1u] += normal_depth;
}
