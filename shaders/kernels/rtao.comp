// rtao: ray-traced ambient occlusion, the notes' A_p by Monte Carlo (shared/integrators/ao.h), from the
// G-buffer's points: adds, for `sample_count` samples of `samples` cosine-weighted rays
// each, (rays that escaped within max_distance, rays cast) to the pixel's accumulator.
// Inputs: the scene buffers, the G-buffer. Parameters (push constants, AoPassParams): the
// tile origin, the sample range, rays per sample, max_distance. One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/bindings.h"
#include "shared/data/ao_data.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = AO_GROUP_X, local_size_y = AO_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GBUFFER) readonly buffer GBuffer { GpuGBufferTexel gbuffer[]; };
layout(std430, binding = BINDING_AO_ACCUM) buffer AoAccum { vec4 ao_accum[]; };
layout(push_constant) uniform PushConstants { AoPassParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/integrators/ao.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    uint pixel = y * frame.width + x;
    GpuGBufferTexel g = gbuffer[pixel];
    vec2 sums = rtao_samples(g.position_depth, vec3(g.normal), pixel, pass.sample_begin,
                             pass.sample_count, pass.samples, pass.max_distance);
    ao_accum[pixel] += vec4(sums, 0.0f, 0.0f);
}
