// photon_scan_add: finishes one level of the prefix sum: adds each block's scanned total
// (from the next level) to the values of the block.
// Inputs/outputs: cells[data_offset ..], cells[sums_offset ..]. Parameters (ScanParams).
// One invocation per value.
#version 460
#extension GL_GOOGLE_include_directive : require

#include "shared/data/photon_bindings.h"
#include "shared/data/photon_data.h"

layout(local_size_x = PHOTON_SCAN_BLOCK) in;

layout(std430, binding = BINDING_BUILD_CELLS) buffer CellBuffer { uint cells[]; };
layout(push_constant) uniform PushConstants { ScanParams scan; };

void main() {
    uint i = gl_GlobalInvocationID.x;
    if (i >= scan.count) return;
    cells[scan.data_offset + i] += cells[scan.sums_offset + gl_WorkGroupID.x];
}
