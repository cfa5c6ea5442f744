// radiosity_hemicube: the notes' hemicube by ray casting. For shooter rows[row_begin + r]
// and hemicube pixel p, the element seen through p (INVALID_ID for none), written at
// items[(row_begin + r) * pixel_count + p]; the host adds up the pixels' delta form
// factors per element (engine/radiosity/hemicube.h).
// Inputs: the scene buffers, the elements, the row ids, the patch trees (to name the
// element a ray hits). Parameters (push constants): the block of rows, the resolution.
// One invocation per (row, pixel); the pixel query is shaders/shared/integrators/hemicube.h.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/radiosity_bindings.h"
#include "shared/math/form_factor.h"
#include "shared/data/radiosity_data.h"
#include "shared/math/surface.h"

layout(local_size_x = RAD_GROUP_SIZE) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_RAD_ELEMENTS) readonly buffer ElementBuffer { GpuElement elements[]; };
layout(std430, binding = BINDING_RAD_ROWS) readonly buffer RowBuffer { uint row_ids[]; };
layout(std430, binding = BINDING_RAD_ITEMS) writeonly buffer ItemBuffer { uint items[]; };
layout(std430, binding = BINDING_RAD_PATCH_NODES) readonly buffer PatchNodeBuffer { GpuPatchNode patch_nodes[]; };
layout(std430, binding = BINDING_RAD_PATCH_ROOTS) readonly buffer PatchRootBuffer { uint patch_roots[]; };
layout(push_constant) uniform PushConstants { HemicubeParams params; };

#include "common/bvh_traverse.glsl"
#include "shared/integrators/patch_lookup.h"
#include "shared/integrators/hemicube.h"

void main() {
    uint p = gl_GlobalInvocationID.x;
    uint r = gl_GlobalInvocationID.y;
    if (p >= params.pixel_count || r >= params.row_count) return;
    uint row = params.row_begin + r;
    items[row * params.pixel_count + p] = hemicube_pixel_element(row_ids[row], p, params.resolution);
}
