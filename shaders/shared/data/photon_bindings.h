// Descriptor bindings and workgroup sizes of the photon-mapping kernels (the scene's are
// in shared/data/bindings.h).
#ifndef LANTERN_SHARED_PHOTON_BINDINGS_H
#define LANTERN_SHARED_PHOTON_BINDINGS_H
#include "shared/data/bindings.h"

// photon_trace.comp: the scene, then
#define BINDING_PHOTON_LIGHTS 10
#define BINDING_GLOBAL_PHOTONS 11
#define BINDING_CAUSTIC_PHOTONS 12
#define BINDING_PHOTON_COUNTERS 13 // uint: [0] global stored, [1] caustic stored (may exceed
                                   // the capacity: the driver then grows the map, retraces)
#define PHOTON_TRACE_BINDING_COUNT 14
#define PHOTON_TRACE_GROUP_SIZE 64
// The photon stages (kernels/photon_stage_*.comp): photon_trace's, then the stages' state
// (shared/data/wavefront.h's queues and counters at the path tracer's stages' numbers, so
// kernels/wavefront_args.comp serves both).
#define BINDING_PHOTON_STAGE_STATE 14 // vec4s per slot: PHOTON_STAGE_STATE_VEC4S
#define BINDING_PHOTON_STAGE_HITS 17  // vec4s per slot: WF_HIT_VEC4S
#define PHOTON_STAGE_BINDING_COUNT 18
// (origin, photon index as bits), (direction, diffuse before: 0 or 1 as bits), (power, 0)
#define PHOTON_STAGE_STATE_VEC4S 3

// Map building (photon_count, photon_scan, photon_scan_add, photon_scatter): one map at a
// time.
#define BINDING_BUILD_PHOTONS 0 // GpuPhoton, in the order they were stored
#define BINDING_BUILD_CELLS 1   // uint: table_size + 1 counts, turned into offsets, then the
                                // scan's block sums
#define BINDING_BUILD_BUCKET 2  // uint per photon: its hash-table entry
#define BINDING_BUILD_CURSOR 3  // uint per table entry: photons placed so far
#define BINDING_BUILD_INDEX 4   // uint per photon: photon indices in cell order
#define PHOTON_BUILD_BINDING_COUNT 5
#define PHOTON_BUILD_GROUP_SIZE 256
#define PHOTON_SCAN_BLOCK 256 // values per work group of the scan (its group size)

// photon_gather.comp: the scene, then
#define BINDING_GATHER_ACCUM 10
#define BINDING_GATHER_GLOBAL_PHOTONS 11
#define BINDING_GATHER_GLOBAL_CELLS 12
#define BINDING_GATHER_GLOBAL_INDEX 13
#define BINDING_GATHER_CAUSTIC_PHOTONS 14
#define BINDING_GATHER_CAUSTIC_CELLS 15
#define BINDING_GATHER_CAUSTIC_INDEX 16
#define PHOTON_GATHER_BINDING_COUNT 17

#endif
