// photon_scatter: places every photon's index in its entry's range (offset from the prefix
// sum + a per-entry atomic cursor). The order inside an entry is the atomics' order, which
// photon_sort then replaces by photon-id order.
// Inputs: the photons' entries, the offsets. Outputs: the index array, the cursors (zeroed
// before). Parameters (GridParams): the photon range. One invocation per photon.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/photon_bindings.h"
#include "shared/data/photon_data.h"

layout(local_size_x = PHOTON_BUILD_GROUP_SIZE) in;

layout(std430, binding = BINDING_BUILD_CELLS) readonly buffer CellBuffer { uint cells[]; };
layout(std430, binding = BINDING_BUILD_BUCKET) readonly buffer BucketBuffer { uint bucket[]; };
layout(std430, binding = BINDING_BUILD_CURSOR) buffer CursorBuffer { uint cursor[]; };
layout(std430, binding = BINDING_BUILD_INDEX) writeonly buffer IndexBuffer { uint index[]; };
layout(push_constant) uniform PushConstants { GridParams grid; };

void main() {
    uint i = grid.first + gl_GlobalInvocationID.x;
    if (gl_GlobalInvocationID.x >= grid.count) return;
    uint h = bucket[i];
    index[cells[h] + atomicAdd(cursor[h], 1u)] = i;
}
