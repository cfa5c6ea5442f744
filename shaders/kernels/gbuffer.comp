// gbuffer: the G-buffer of the AO views, one GpuGBufferTexel per pixel (world position and
// distance, shading normal towards the camera, primitive id, albedo) of the camera ray
// through the pixel's centre; triangles and analytic spheres alike (shared/integrators/gbuffer.h).
// Inputs: the scene buffers. Parameters (push constants, AoPassParams): the tile origin.
// One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/data/bindings.h"
#include "shared/data/ao_data.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = AO_GROUP_X, local_size_y = AO_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GBUFFER) writeonly buffer GBuffer { GpuGBufferTexel gbuffer[]; };
layout(push_constant) uniform PushConstants { AoPassParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"
#include "shared/integrators/gbuffer.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    gbuffer[y * frame.width + x] = gbuffer_texel(x, y);
}
