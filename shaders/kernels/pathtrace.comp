// pathtrace: adds `sample_count` path-traced samples per pixel of one tile to the
// accumulation buffer (rgb = sum of radiance, w = number of samples).
// Inputs: the scene buffers (BVH2 nodes, primitives, materials, emitters, point lights,
// frame parameters). Parameters (push constants): the tile origin and the sample range.
// One invocation per pixel; the integrator is shaders/shared/path_integrator.h.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/bindings.h"
#include "shared/camera.h"
#include "shared/rng.h"
#include "shared/sobol.h"
#include "shared/surface.h"

layout(local_size_x = PATHTRACE_GROUP_X, local_size_y = PATHTRACE_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_ACCUM) buffer AccumBuffer { vec4 accum[]; };
layout(std430, binding = BINDING_AOV) buffer AovBuffer { vec4 aov[]; };
layout(push_constant) uniform PushConstants { PassParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/path_integrator.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    vec3 sum = pixel_radiance_sum(x, y, pass.sample_begin, pass.sample_count);
    uint pixel = y * frame.width + x;
    accum[pixel] += vec4(sum, float(pass.sample_count));
}
