// radiosity_display: adds `sample_count` jittered primary-ray samples per pixel of one tile
// of the radiosity solution (Gouraud-shaded vertex radiances, or a final gather into them)
// to the accumulation buffer (exact sums of R, G, B and the number of samples, four i64vec2
// a pixel: shared/math/exact_sum.h).
// Inputs: the scene buffers, the patch trees, each element's shading vertices and the
// vertex radiances. Parameters (push constants): the tile origin, the sample range, the
// mode, the rectangle the accumulation buffer holds. One invocation per pixel; the display is shaders/shared/integrators/radiosity_display.h.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/data/radiosity_bindings.h"
#include "shared/math/camera.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"

layout(local_size_x = RAD_DISPLAY_GROUP_X, local_size_y = RAD_DISPLAY_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_RAD_PATCH_NODES) readonly buffer PatchNodeBuffer { GpuPatchNode patch_nodes[]; };
layout(std430, binding = BINDING_RAD_PATCH_ROOTS) readonly buffer PatchRootBuffer { uint patch_roots[]; };
layout(std430, binding = BINDING_RAD_ELEMENT_SHADING) readonly buffer ElementShadingBuffer { GpuElementShading element_shading[]; };
layout(std430, binding = BINDING_RAD_VERTEX_RADIANCE) readonly buffer VertexRadianceBuffer { vec4 vertex_radiance[]; };
layout(std430, binding = BINDING_RAD_ACCUM) buffer AccumBuffer { i64vec2 accum[]; };
layout(push_constant) uniform PushConstants { RadiosityDisplayParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/radiosity_display.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height || !accum_contains(pass.accum, x, y)) return;
    i64vec2 sums[4];
    radiosity_pixel_sums(x, y, pass.sample_begin, pass.sample_count, pass.mode, sums[0], sums[1],
                         sums[2]);
    sums[3] = exact_from_count(pass.sample_count);
    uint pixel = 4u * accum_index(pass.accum, x, y);
    for (uint c = 0u; c < 4u; ++c) accum[pixel + c] = exact_add(accum[pixel + c], sums[c]);
}
