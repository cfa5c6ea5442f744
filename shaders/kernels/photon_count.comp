// photon_count: the first step of the map build (a counting sort by hash-table entry):
// finds each photon's entry and counts the photons of every entry.
// Inputs: the photons. Outputs: the entry of each photon; the counts (atomics, on a zeroed
// table). Parameters (GridParams): photon range, table size, cell size. One invocation per
// photon.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/photon_bindings.h"
#include "shared/data/photon_data.h"
#include "shared/data/photon_grid.h"

layout(local_size_x = PHOTON_BUILD_GROUP_SIZE) in;

layout(std430, binding = BINDING_BUILD_PHOTONS) readonly buffer PhotonBuffer { GpuPhoton photons[]; };
layout(std430, binding = BINDING_BUILD_CELLS) buffer CellBuffer { uint cells[]; };
layout(std430, binding = BINDING_BUILD_BUCKET) buffer BucketBuffer { uint bucket[]; };
layout(push_constant) uniform PushConstants { GridParams grid; };

void main() {
    uint i = grid.first + gl_GlobalInvocationID.x;
    if (gl_GlobalInvocationID.x >= grid.count) return;
    uint h = photon_bucket(vec3(photons[i].position), grid.cell_size, grid.table_size);
    bucket[i] = h;
    atomicAdd(cells[h], 1u);
}
