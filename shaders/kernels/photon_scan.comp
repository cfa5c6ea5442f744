// photon_scan: one level of the exclusive prefix sum of the map build. Each work group
// scans PHOTON_SCAN_BLOCK values in place (Hillis–Steele in shared memory) and writes its
// block's total to the next level, which is scanned the same way and added back by
// photon_scan_add; levels repeat until one block remains, so any table size whose blocks
// fit the dispatch limit works.
// Inputs/outputs: cells[data_offset ..] (values → exclusive sums), cells[sums_offset ..]
// (one total per block). Parameters (ScanParams). One invocation per value.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/photon_bindings.h"
#include "shared/data/photon_data.h"

layout(local_size_x = PHOTON_SCAN_BLOCK) in;

layout(std430, binding = BINDING_BUILD_CELLS) buffer CellBuffer { uint cells[]; };
layout(push_constant) uniform PushConstants { ScanParams scan; };

shared uint partial[PHOTON_SCAN_BLOCK];

void main() {
    uint local = gl_LocalInvocationID.x;
    uint i = gl_GlobalInvocationID.x;
    uint value = i < scan.count ? cells[scan.data_offset + i] : 0u;
    partial[local] = value;
    barrier();
    for (uint step = 1u; step < PHOTON_SCAN_BLOCK; step *= 2u) {
        uint add = local >= step ? partial[local - step] : 0u;
        barrier();
        partial[local] += add;
        barrier();
    }
    if (i < scan.count) cells[scan.data_offset + i] = partial[local] - value;
    if (local == PHOTON_SCAN_BLOCK - 1u) cells[scan.sums_offset + gl_WorkGroupID.x] = partial[local];
}
