// ssao: the notes' screen-space ambient occlusion of each pixel from the G-buffer alone
// (shared/integrators/ssao.h: a rotated normal-oriented hemisphere kernel projected to the screen and
// compared with the depth there, with a range check and falloff), before the blur.
// Inputs: the frame parameters, the G-buffer. Parameters (push constants, AoPassParams):
// the tile origin, kernel size, radius, bias. One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/bindings.h"
#include "shared/data/ao_data.h"

layout(local_size_x = AO_GROUP_X, local_size_y = AO_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GBUFFER) readonly buffer GBuffer { GpuGBufferTexel gbuffer[]; };
layout(std430, binding = BINDING_SSAO_RAW) buffer SsaoRaw { float ssao_raw[]; };
layout(push_constant) uniform PushConstants { AoPassParams pass; };

#include "shared/integrators/ssao.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    ssao_raw[y * frame.width + x] = ssao_pixel(x, y, pass);
}
