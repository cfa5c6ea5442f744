// photon_gather: one pass of the photon-mapped image: one camera sample per pixel of a
// tile, shaded by shared/integrators/photon_gather.h from the two maps built this pass, added to the
// accumulation buffer (exact sums of R, G, B and the number of samples, four i64vec2 a pixel:
// shared/math/exact_sum.h).
// Inputs: the scene buffers; for each map its photons, table offsets and cell-ordered
// indices. Parameters (GatherParams): tile, sample index, radius, cell size, table sizes,
// map sizes, final-gather rays, the rectangle the accumulation buffer holds. One invocation per pixel.
#version 460
#extension GL_GOOGLE_include_directive : require
#extension GL_EXT_shader_explicit_arithmetic_types_int64 : require

#include "shared/data/photon_bindings.h"
#include "shared/math/camera.h"
#include "shared/math/rng.h"
#include "shared/math/pixel_sample.h"
#include "shared/math/sobol.h"
#include "shared/math/surface.h"
#include "shared/data/photon_data.h"
#include "shared/data/photon_grid.h"

layout(local_size_x = PATHTRACE_GROUP_X, local_size_y = PATHTRACE_GROUP_Y) in;

#include "kernels/scene_bindings.glsl"
layout(std430, binding = BINDING_GATHER_ACCUM) buffer AccumBuffer { i64vec2 accum[]; };
layout(std430, binding = BINDING_GATHER_GLOBAL_PHOTONS) readonly buffer GlobalPhotons { GpuPhoton global_photons[]; };
layout(std430, binding = BINDING_GATHER_GLOBAL_CELLS) readonly buffer GlobalCells { uint global_cells[]; };
layout(std430, binding = BINDING_GATHER_GLOBAL_INDEX) readonly buffer GlobalIndex { uint global_index[]; };
layout(std430, binding = BINDING_GATHER_CAUSTIC_PHOTONS) readonly buffer CausticPhotons { GpuPhoton caustic_photons[]; };
layout(std430, binding = BINDING_GATHER_CAUSTIC_CELLS) readonly buffer CausticCells { uint caustic_cells[]; };
layout(std430, binding = BINDING_GATHER_CAUSTIC_INDEX) readonly buffer CausticIndex { uint caustic_index[]; };
layout(push_constant) uniform PushConstants { GatherParams gather; };

#include "common/bvh_traverse.glsl"
#include "shared/math/bsdf.h"
#include "shared/math/noise.h"
#include "shared/integrators/texture_eval.h"
#include "shared/integrators/environment.h"
#include "shared/integrators/path_integrator.h"

uint photon_cell_begin(uint map, uint entry) {
    return map == PHOTON_MAP_GLOBAL ? global_cells[entry] : caustic_cells[entry];
}
uint photon_cell_end(uint map, uint entry) {
    return map == PHOTON_MAP_GLOBAL ? global_cells[entry + 1u] : caustic_cells[entry + 1u];
}
// (An if, not ?:, which glslang compiles to a store of mismatched struct types.)
GpuPhoton photon_at(uint map, uint i) {
    GpuPhoton p;
    if (map == PHOTON_MAP_GLOBAL)
        p = global_photons[global_index[i]];
    else
        p = caustic_photons[caustic_index[i]];
    return p;
}

#include "shared/integrators/photon_gather.h"

void main() {
    uint x = gl_GlobalInvocationID.x + gather.tile_x;
    uint y = gl_GlobalInvocationID.y + gather.tile_y;
    if (x >= frame.width || y >= frame.height || !accum_contains(gather.accum, x, y)) return;
    PhotonLookup global_map;
    global_map.radius = gather.radius;
    global_map.cell_size = gather.cell_size;
    global_map.table_size = gather.global_table_size;
    global_map.count = gather.global_count;
    PhotonLookup caustic_map = global_map;
    caustic_map.table_size = gather.caustic_table_size;
    caustic_map.count = gather.caustic_count;
    vec3 origin;
    vec3 dir;
    SampleKey key = pixel_sample_ray(frame, x, y, gather.sample_index, origin, dir);
    vec3 c = photon_radiance(origin, dir, key, gather.final_gather, global_map, caustic_map);
    c = finite_or_black(c);
    uint pixel = 4u * accum_index(gather.accum, x, y);
    for (uint k = 0u; k < 3u; ++k)
        accum[pixel + k] = exact_add(accum[pixel + k], exact_from_float(c[k]));
    accum[pixel + 3u] = exact_add(accum[pixel + 3u], exact_from_count(1u));
}
