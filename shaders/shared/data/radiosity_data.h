// The radiosity structs the GPU reads (engine/radiosity builds them), from 16-byte words.
//
// An *element* is one side of a leaf patch: patches are triangles cut from the scene's
// triangles by 1-to-4 subdivision, and each side that can see the rest of the scene is an
// unknown of the radiosity system. Radiosities are kept in radiance units (B / pi), so the
// system reads L_i = Le_i + rho_i sum_j F_ij L_j and displays without conversion.
#ifndef LANTERN_SHARED_RADIOSITY_DATA_H
#define LANTERN_SHARED_RADIOSITY_DATA_H
#include "shared/math/prelude.h"
#include "shared/data/accum_window.h"

SHARED_BEGIN

// 64 bytes. p0..p2: the patch's corners in the order of its root triangle (so the side's
// normal is +-the root's winding normal). p0.w = area. normal: unit, pointing out of this
// side; normal.w = 0 for the front side (the winding normal's), 1 for the back.
struct GpuElement {
    vec4 p0;
    vec4 p1;
    vec4 p2;
    vec4 normal;
};
STATIC_ASSERT_SIZE(GpuElement, 64);

// 16 bytes. A node of the subdivision tree of one scene triangle. child: the first of four
// consecutive children (corner 0, corner 1, corner 2, centre; see patch_child_at), or
// INVALID_ID for a leaf. A leaf's elements per side, INVALID_ID where that side is not one.
struct GpuPatchNode {
    uint child;
    uint element_front;
    uint element_back;
    uint pad0;
};
STATIC_ASSERT_SIZE(GpuPatchNode, 16);

// 32 bytes. Where an element's displayed radiance comes from: the vertex radiances at its
// corners and at the midpoints of its edges. A midpoint is INVALID_ID unless a finer
// neighbour has a vertex there (then the element follows it, so shading stays continuous
// across the T-vertex); otherwise it is the mean of the edge's ends.
struct GpuElementShading {
    uint corner0;
    uint corner1;
    uint corner2;
    uint mid01;
    uint mid12;
    uint mid20;
    uint pad0;
    uint pad1;
};
STATIC_ASSERT_SIZE(GpuElementShading, 32);

const uint FORM_FACTOR_CONTOUR = 0u;
const uint FORM_FACTOR_MONTE_CARLO = 1u;

// What the form-factor kernel writes for row id i and column j:
const uint FF_ROWS = 0u;    // F(i -> j), the matrix's row i, estimated from i's points
const uint FF_COLUMNS = 1u; // F(j -> i), its column i (what every element gathers from i),
                            // each estimated from j's points as its row would be

// 48 bytes of push constants: for r < row_count and c < column_count, with
// i = rows[row_begin + r] and j = column_begin + c, the entry `mode` asks for, written at
// out[(row_begin + r) * element_count + j].
struct FormFactorParams {
    uint row_begin;
    uint row_count;
    uint column_begin;
    uint column_count;
    uint samples;
    uint method; // FORM_FACTOR_*
    uint seed;
    uint element_count;
    uint mode; // FF_*
    uint pad0;
    uint pad1;
    uint pad2;
};
STATIC_ASSERT_SIZE(FormFactorParams, 48);

// 16 bytes of push constants: for shooter rows[row_begin + r] and hemicube pixel p, the
// element seen through p, at out[r * pixel_count + p].
struct HemicubeParams {
    uint row_begin;
    uint row_count;
    uint resolution;
    uint pixel_count;
};
STATIC_ASSERT_SIZE(HemicubeParams, 16);

const uint DISPLAY_GOURAUD = 0u;
const uint DISPLAY_FINAL_GATHER = 1u;

// 48 bytes of push constants of the display: a tile, a range of samples, the mode, the
// pixels of the accumulation buffer.
struct RadiosityDisplayParams {
    uint tile_x;
    uint tile_y;
    uint sample_begin;
    uint sample_count;
    uint mode; // DISPLAY_*
    uint pad0;
    uint pad1;
    uint pad2;
    AccumWindow accum;
};
STATIC_ASSERT_SIZE(RadiosityDisplayParams, 48);

SHARED_END
#endif
