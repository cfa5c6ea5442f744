// Voronoi diagrams as a texture (cellular noise, Worley 1996): one feature point per unit
// cell of space, jittered inside its cell by a hash of the cell, and for a point p the
// distances F1 and F2 to the nearest and second-nearest feature points and the cell of the
// nearest (the Voronoi cell p lies in). Exact: the cells are searched in rings of growing
// Chebyshev radius around p's cell, and the search stops once no point farther out can
// beat F2 (a point r + 1 cells out is at least r + the distance from p to its cell's
// nearest face away). Written here: the notes' computational geometry chapter, evaluated
// per shading point, has no library on the GPU.
#ifndef LANTERN_SHARED_VORONOI_H
#define LANTERN_SHARED_VORONOI_H
#include "shared/math/rng.h"

SHARED_BEGIN

struct VoronoiResult {
    float f1;    // distance to the nearest feature point
    float f2;    // to the second nearest
    ivec3 cell;  // the nearest one's cell
};

INLINE uint voronoi_cell_hash(ivec3 c) {
    return hash_combine(hash_combine(mix_bits(uint(c.x) + 0x9e3779b9u), uint(c.y)), uint(c.z));
}

// The feature point of cell c: c plus a point in [0, 1)³.
INLINE vec3 voronoi_feature(ivec3 c) {
    uint h = voronoi_cell_hash(c);
    uint h2 = mix_bits(h ^ 0x85ebca6bu);
    uint h3 = mix_bits(h2 ^ 0xc2b2ae35u);
    return vec3(c) + vec3(bits_to_unit_float(h), bits_to_unit_float(h2), bits_to_unit_float(h3));
}

// A colour in [0, 1)³ for cell c.
INLINE vec3 voronoi_cell_color(ivec3 c) {
    uint h = mix_bits(voronoi_cell_hash(c) ^ 0x27d4eb2fu);
    uint h2 = mix_bits(h ^ 0x165667b1u);
    uint h3 = mix_bits(h2 ^ 0xd3a2646cu);
    return vec3(bits_to_unit_float(h), bits_to_unit_float(h2), bits_to_unit_float(h3));
}

INLINE void voronoi_consider(vec3 p, ivec3 c, INOUT(VoronoiResult) r) {
    float d = length(voronoi_feature(c) - p);
    if (d < r.f1) {
        r.f2 = r.f1;
        r.f1 = d;
        r.cell = c;
    } else if (d < r.f2) {
        r.f2 = d;
    }
}

INLINE VoronoiResult voronoi(vec3 p) {
    vec3 base = floor(p);
    ivec3 c = ivec3(base);
    vec3 f = p - base;
    // The distance from p to the nearest face of its cell.
    float margin = min(min(min(f.x, f.y), f.z), min(min(1.0f - f.x, 1.0f - f.y), 1.0f - f.z));
    VoronoiResult r;
    r.f1 = 1e30f;
    r.f2 = 1e30f;
    r.cell = c;
    voronoi_consider(p, c, r);
    // With one point per cell, F2 <= sqrt(2² + 1 + 1) < 3 after ring 1, so rings up to 3
    // always suffice; most points stop after ring 1.
    for (int ring = 1; ring <= 3; ++ring) {
        for (int dz = -ring; dz <= ring; ++dz)
            for (int dy = -ring; dy <= ring; ++dy)
                for (int dx = -ring; dx <= ring; ++dx) {
                    if (max(max(abs(dx), abs(dy)), abs(dz)) != ring) continue;
                    voronoi_consider(p, c + ivec3(dx, dy, dz), r);
                }
        if (r.f2 <= float(ring) + margin) break;
    }
    return r;
}

// The texture's patterns (GpuTexture's param): F1, the cell borders F2 − F1, or a colour per
// cell.
const uint VORONOI_F1 = 0u;
const uint VORONOI_BORDERS = 1u;
const uint VORONOI_CELLS = 2u;

// The texture's value at p: its two colours mixed by the pattern.
INLINE vec3 voronoi_texture(vec3 p, uint pattern, vec3 a, vec3 b) {
    VoronoiResult r = voronoi(p);
    if (pattern == VORONOI_CELLS) return mix(a, b, voronoi_cell_color(r.cell));
    float t = pattern == VORONOI_BORDERS ? r.f2 - r.f1 : r.f1;
    return mix(a, b, clamp(t, 0.0f, 1.0f));
}

SHARED_END
#endif
