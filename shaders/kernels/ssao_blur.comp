// ssao_blur: the depth-aware blur of the SSAO image (the notes' low-pass pass,
// shared/integrators/ssao.h): each pixel averages the (2·blur + 1)² neighbours on its own surface.
// Inputs: the frame parameters, the G-buffer, the SSAO before the blur. Parameters (push
// constants, AoPassParams): the tile origin, the blur radius, the SSAO radius (the depth
// scale). One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/bindings.h"
#include "shared/data/ao_data.h"

layout(local_size_x = AO_GROUP_X, local_size_y = AO_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GBUFFER) readonly buffer GBuffer { GpuGBufferTexel gbuffer[]; };
layout(std430, binding = BINDING_SSAO_RAW) readonly buffer SsaoRaw { float ssao_raw[]; };
layout(std430, binding = BINDING_SSAO) writeonly buffer SsaoOut { float ssao_out[]; };
layout(push_constant) uniform PushConstants { AoPassParams pass; };

#include "shared/integrators/ssao.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height) return;
    ssao_out[y * frame.width + x] = ssao_blur_pixel(x, y, pass);
}
