// The photon map's structure: a hashed uniform grid. Space is cut into cubes of edge
// cell_size = 2r (r the gather radius), each cube hashed to one of table_size entries (a
// power of two); photons are sorted by entry (a counting sort), so the photons of an entry
// are one contiguous range. A sphere of radius r touches at most the 2×2×2 cubes nearest
// its centre; far cubes that share their entries only cost distance tests.
#ifndef LANTERN_SHARED_PHOTON_GRID_H
#define LANTERN_SHARED_PHOTON_GRID_H
#include "shared/math/constants.h"
#include "shared/math/rng.h"

SHARED_BEGIN

INLINE uint photon_cell_hash(ivec3 c, uint table_size) {
    uint h = uint(c.x) * 73856093u ^ uint(c.y) * 19349663u ^ uint(c.z) * 83492791u;
    return mix_bits(h) & (table_size - 1u);
}

INLINE uint photon_bucket(vec3 p, float cell_size, uint table_size) {
    return photon_cell_hash(ivec3(floor(p / cell_size)), table_size);
}

// The table entries of the 2×2×2 cells a sphere of radius cell_size / 2 about p touches,
// each once (two cells may share an entry: reading it twice would count its photons twice).
struct PhotonBuckets {
    uint entry[8];
    uint count;
};

INLINE PhotonBuckets photon_lookup_buckets(vec3 p, float cell_size, uint table_size) {
    PhotonBuckets b;
    b.count = 0u;
    ivec3 base = ivec3(floor(p / cell_size - vec3(0.5f)));
    for (int i = 0; i < 8; ++i) {
        ivec3 c = base + ivec3(i & 1, (i >> 1) & 1, (i >> 2) & 1);
        uint h = photon_cell_hash(c, table_size);
        bool seen = false;
        for (uint j = 0u; j < b.count; ++j) seen = seen || b.entry[j] == h;
        if (!seen) {
            b.entry[b.count] = h;
            b.count += 1u;
        }
    }
    return b;
}

// Photons farther than this fraction of the radius from the gather point's tangent plane
// lie on another surface and are left out.
const float PHOTON_DISC_THICKNESS = 0.1f;

// The Epanechnikov kernel on the tangent disk, normalised so that it integrates to 1 over
// the disk of radius r: (2 / (π r²)) (1 − d²/r²). Photons carry flux, so summing
// f · Φ · K over the photons within r estimates reflected radiance.
INLINE float photon_kernel(float d2, float r2) { return (2.0f * INV_PI / r2) * (1.0f - d2 / r2); }

SHARED_END
#endif
