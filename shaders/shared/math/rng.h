// Counter-based random numbers (DESIGN decision 2). A number is a pure function of
// (pixel, sample index, bounce, dimension, seed), so the GPU kernels and the Embree
// reference draw identical numbers, and passes or tiles of a render merge exactly.
#ifndef LANTERN_SHARED_RNG_H
#define LANTERN_SHARED_RNG_H
#include "shared/math/prelude.h"

SHARED_BEGIN

// Dimensions used at each bounce; a bounce owns RNG_DIMS_PER_BOUNCE consecutive ones.
const uint RNG_DIMS_PER_BOUNCE = 16u;
const uint DIM_PIXEL_X = 0u;     // bounce 0 only: jitter inside the pixel (Sobol, see sobol.h)
const uint DIM_PIXEL_Y = 1u;
const uint DIM_LENS_U = 2u;      // bounce 0 only
const uint DIM_LENS_V = 3u;
const uint DIM_LIGHT_PICK = 4u;
const uint DIM_LIGHT_U = 5u;
const uint DIM_LIGHT_V = 6u;
const uint DIM_BSDF_U = 7u;
const uint DIM_BSDF_V = 8u;
const uint DIM_ROULETTE = 9u;
const uint DIM_BSDF_PICK = 10u;  // which lobe (reflect / refract, diffuse / specular)
const uint DIM_LIGHT_KIND = 11u; // emitters or the environment map

// A 32-bit finaliser with full avalanche (MurmurHash3's fmix32 constants).
INLINE uint mix_bits(uint h) {
    h ^= h >> 16;
    h *= 0x85ebca6bu;
    h ^= h >> 13;
    h *= 0xc2b2ae35u;
    h ^= h >> 16;
    return h;
}

INLINE uint hash_combine(uint h, uint v) { return mix_bits(h ^ (v * 0x9e3779b9u + 0x7f4a7c15u)); }

INLINE uint rng_hash(uint pixel, uint sample_index, uint dimension, uint seed) {
    uint h = mix_bits(seed + 0x632be5abu);
    h = hash_combine(h, pixel);
    h = hash_combine(h, sample_index);
    h = hash_combine(h, dimension);
    return h;
}

// Maps 32 random bits to [0, 1) with 24 bits of precision (exactly representable).
INLINE float bits_to_unit_float(uint bits) { return float(bits >> 8) * (1.0f / 16777216.0f); }

// Where a sample's random numbers come from: the key of one path.
struct SampleKey {
    uint pixel;
    uint sample_index;
    uint seed;
    uint pad;
};

INLINE float sample_1d(SampleKey key, uint bounce, uint dimension) {
    return bits_to_unit_float(
        rng_hash(key.pixel, key.sample_index, bounce * RNG_DIMS_PER_BOUNCE + dimension, key.seed));
}

INLINE vec2 sample_2d(SampleKey key, uint bounce, uint dimension) {
    return vec2(sample_1d(key, bounce, dimension), sample_1d(key, bounce, dimension + 1u));
}

SHARED_END
#endif
