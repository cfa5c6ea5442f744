// photon_sort: the last step of the map build: orders each hash-table entry's photon indices
// by photon id (photon index × PHOTON_MAX_BOUNCES + bounce, unique in a pass), undoing the
// order photon_trace's and photon_scatter's atomics left them in. The gather then sums an
// entry's photons in one order on every run, so a render is byte-identical run to run, and
// in the order the Embree twin stores them (photon order).
// Inputs: the photons, the entries' offsets. Outputs: the index array, sorted within entries.
// Parameters (GridParams): first entry and entry count of the dispatch (table_size, cell
// size unused). One invocation per table entry: an insertion sort of its (few) photons.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/photon_bindings.h"
#include "shared/data/photon_data.h"

layout(local_size_x = PHOTON_BUILD_GROUP_SIZE) in;

layout(std430, binding = BINDING_BUILD_PHOTONS) readonly buffer PhotonBuffer { GpuPhoton photons[]; };
layout(std430, binding = BINDING_BUILD_CELLS) readonly buffer CellBuffer { uint cells[]; };
layout(std430, binding = BINDING_BUILD_INDEX) buffer IndexBuffer { uint index[]; };
layout(push_constant) uniform PushConstants { GridParams grid; };

uint photon_id(uint i) { return floatBitsToUint(photons[i].position.w); }

void main() {
    if (gl_GlobalInvocationID.x >= grid.count) return;
    uint entry = grid.first + gl_GlobalInvocationID.x;
    uint begin = cells[entry], end = cells[entry + 1u];
    for (uint j = begin + 1u; j < end; ++j) {
        uint moving = index[j];
        uint id = photon_id(moving);
        uint k = j;
        while (k > begin && photon_id(index[k - 1u]) > id) {
            index[k] = index[k - 1u];
            --k;
        }
        index[k] = moving;
    }
}
