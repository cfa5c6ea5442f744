// The photon maps' GPU structs (built from 16-byte words, std430 and C++ agree on them) and
// the push constants of the photon kernels; docs/photon-mapping.md describes the pipeline.
#ifndef LANTERN_SHARED_PHOTON_DATA_H
#define LANTERN_SHARED_PHOTON_DATA_H
#include "shared/math/prelude.h"
#include "shared/data/accum_window.h"

SHARED_BEGIN

// The two maps: photons after at least one diffuse bounce (indirect light), and photons
// that reached their first diffuse surface through specular bounces only (caustics).
// Direct light (light → diffuse) is stored in neither: the gather takes it by next-event
// estimation, so every light path is counted exactly once.
const uint PHOTON_MAP_GLOBAL = 0u;
const uint PHOTON_MAP_CAUSTIC = 1u;

// Bounces a photon may make; also the stride of a stored photon's id (photon index × this +
// bounce), by which the tests match the two backends' maps.
const uint PHOTON_MAX_BOUNCES = 64u;

// 48 bytes. A photon stored at a diffuse hit.
struct GpuPhoton {
    vec4 position;  // xyz: where it landed; w: its id, photon index × PHOTON_MAX_BOUNCES +
                    // bounce (uint bits), the same on both backends
    vec4 direction; // xyz: unit direction it travelled (into the surface); w: unused
    vec4 power;     // rgb: flux it carries (W); w: unused
};
STATIC_ASSERT_SIZE(GpuPhoton, 48);

const uint PHOTON_LIGHT_EMITTER = 0u;  // an emissive primitive (GpuEmitter index)
const uint PHOTON_LIGHT_PUNCTUAL = 1u; // a point, spot or directional light (GpuPointLight)
const uint PHOTON_LIGHT_ENVIRONMENT = 2u; // the environment (map or constant background),
                                          // shining on the scene's bounding disc

// 32 bytes. A light photons leave from, chosen in proportion to its power.
struct GpuPhotonLight {
    vec4 power; // rgb: emitted power (W); w: probability of choosing it
    vec4 info;  // uint bits: x kind (PHOTON_LIGHT_*), y index; z: cumulative probability
                // up to and including it (float); w: unused
};
STATIC_ASSERT_SIZE(GpuPhotonLight, 32);

// 48 bytes of push constants for a batch of photons.
struct PhotonParams {
    uint photon_begin;     // first photon index of the batch
    uint photon_count;     // photons in the batch
    uint photons_per_pass; // N: every photon carries 1/N of the light it leaves
    uint pass;             // photon pass (progressive photon mapping: one per image pass)
    uint global_capacity;  // room in the global map; photons beyond it are counted, not stored
    uint caustic_capacity;
    uint light_count;
    uint max_bounces;
    vec4 bounds; // the scene's bounding sphere (xyz centre, w radius): directional lights
                 // shine from a disk of that radius
};
STATIC_ASSERT_SIZE(PhotonParams, 48);

// 16 bytes of push constants for the map-building kernels (count, scatter).
struct GridParams {
    uint first;      // first photon of the dispatch
    uint count;      // photons in the dispatch
    uint table_size; // hash-table entries, a power of two
    float cell_size; // grid cell edge: twice the gather radius
};
STATIC_ASSERT_SIZE(GridParams, 16);

// 16 bytes of push constants for one level of the prefix sum.
struct ScanParams {
    uint data_offset; // where the values of this level start (uint index)
    uint count;       // values at this level
    uint sums_offset; // where this level writes (scan) or reads (add) one sum per block
    uint pad0;
};
STATIC_ASSERT_SIZE(ScanParams, 16);

// 64 bytes of push constants for a tile of the gather.
struct GatherParams {
    uint tile_x;
    uint tile_y;
    uint sample_index; // the camera sample of this pass
    uint final_gather; // rays of the optional final gather (0: read the global map at once)
    float radius;      // this pass's gather radius (both maps)
    float cell_size;
    uint global_table_size;
    uint caustic_table_size;
    uint global_count;
    uint caustic_count;
    uint pad0;
    uint pad1;
    AccumWindow accum; // the pixels of the accumulation buffer
};
STATIC_ASSERT_SIZE(GatherParams, 64);

SHARED_END
#endif
