// radiosity_display: adds `sample_count` jittered primary-ray samples per pixel of one tile
// of the radiosity solution (Gouraud-shaded vertex radiances, or a final gather into them)
// to the accumulation buffer (rgb = sum of radiance, w = number of samples).
// Inputs: the scene buffers, the patch trees, each element's shading vertices and the
// vertex radiances. Parameters (push constants): the tile origin, the sample range, the
// mode, the rectangle the accumulation buffer holds. One invocation per pixel; the display is shaders/shared/integrators/radiosity_display.h.
#version 460
#extension GL_GOOGLE_include_directive : require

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
layout(std430, binding = BINDING_RAD_ACCUM) buffer AccumBuffer { vec4 accum[]; };
layout(push_constant) uniform PushConstants { RadiosityDisplayParams pass; };

#include "common/bvh_traverse.glsl"
#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/radiosity_display.h"

void main() {
    uint x = gl_GlobalInvocationID.x + pass.tile_x;
    uint y = gl_GlobalInvocationID.y + pass.tile_y;
    if (x >= frame.width || y >= frame.height || !accum_contains(pass.accum, x, y)) return;
    vec3 sum = radiosity_pixel_sum(x, y, pass.sample_begin, pass.sample_count, pass.mode);
    uint pixel = accum_index(pass.accum, x, y);
    accum[pixel] += vec4(sum, float(pass.sample_count));
}
