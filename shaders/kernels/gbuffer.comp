// gbuffer: the G-buffer of the AO views, one GpuGBufferTexel per pixel (world position and
// distance, shading normal towards the camera, primitive id, albedo) of the camera ray
// through the pixel's centre; triangles and analytic spheres alike (shared/gbuffer.h).
// Inputs: the scene buffers. Parameters (push constants, AoPassParams): the tile origin.
// One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/bindings.h"
#include "shared/ao_data.h"
#include "shared/camera.h"
#include "shared/rng.h"
#include "shared/pixel_sample.h"
#include "shared/sobol.h"
#include "shared/surface.h"

layout(local_size_x = AO_GROUP_X, local_size_y = AO_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GBUFFER) writeonly buffer GBuffer { GpuGBufferTexel gbuffer[]; };
layout(push_constant) uniform PushConstants { AoPassParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/bsdf.h"
#include "shared/noise.h"
#include "shared/texture_eval.h"
#include "shared/environment.h"
#include "shared/path_integrator.h"
#include "shared/gbuffer.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    gbuffer[y * frame.width + x] = gbuffer_texel(x, y);
}
