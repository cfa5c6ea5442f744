// Pixel jitter that is stratified for every prefix of the sample sequence: the first two
// Sobol dimensions, Owen-scrambled per pixel (nested uniform scrambling in the hash-based
// form of Burley, "Practical Hash-based Owen Scrambling", JCGT 2020). Every power-of-two
// prefix is a (0, m, 2)-net: one sample in each of the 2^m elementary intervals of every
// shape, so a render split into passes stays stratified and merges exactly.
#ifndef LANTERN_SHARED_SOBOL_H
#define LANTERN_SHARED_SOBOL_H
#include "shared/math/rng.h"

SHARED_BEGIN

// Second Sobol dimension (its generator matrix is Pascal's triangle mod 2).
INLINE uint sobol_dimension_1(uint index) {
    uint result = 0u;
    uint direction = 0x80000000u;
    for (uint i = index; i != 0u; i >>= 1) {
        if ((i & 1u) != 0u) result ^= direction;
        direction ^= direction >> 1;
    }
    return result;
}

// A permutation of bit-reversed values in which each bit is flipped by a function of the
// bits below it only: after reversing back, each bit depends only on the more significant
// ones, which is exactly a nested (Owen) scramble.
INLINE uint owen_scramble(uint value, uint seed) {
    uint x = bitfieldReverse(value);
    x += seed;
    x ^= x * 0x6c50b47cu;
    x ^= x * 0xb82f1e52u;
    x ^= x * 0xc7afe638u;
    x ^= x * 0x8d22f6e6u;
    return bitfieldReverse(x);
}

// Position in [0,1)^2 inside pixel `pixel` of sample `sample_index`.
INLINE vec2 pixel_jitter(SampleKey key) {
    uint sx = rng_hash(key.pixel, 0xffffffffu, DIM_PIXEL_X, key.seed);
    uint sy = rng_hash(key.pixel, 0xffffffffu, DIM_PIXEL_Y, key.seed);
    uint x = owen_scramble(bitfieldReverse(key.sample_index), sx);
    uint y = owen_scramble(sobol_dimension_1(key.sample_index), sy);
    return vec2(bits_to_unit_float(x), bits_to_unit_float(y));
}

SHARED_END
#endif
