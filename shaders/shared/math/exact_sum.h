// Exact sums of float samples, so that a pixel's sum does not depend on how its samples were
// grouped into passes, bands, farm tasks or merged files (DESIGN decision 2: samples are
// indexed, and any split of them is one render). Float addition is not associative:
// ((a + b) + c) and (a + (b + c)) can differ in the last bit, so two runs of 2 samples merged
// were only close to one run of 4. Integer addition is associative, so each sample is split,
// exactly, into integers, and the integers are added.
//
// An exact sum is a pair of 64-bit integers (whole, fraction): the sum of the samples' whole
// parts trunc(x), and of their fractional parts x - trunc(x) in units of 2^-40. Both parts
// are exact in float arithmetic (trunc, and a subtraction whose result is representable, and
// a product by a power of two), and so is their conversion to integers, for every float of
// magnitude in [2^-17, 2^40): its 24-bit significand lands on whole units. Smaller
// magnitudes lose the bits below 2^-40 (about 10^-12, invisible in any radiance), larger ones
// are clamped to just under 2^40, and Inf and NaN count as 0. Either part of a sum stays
// exact for 2^23 samples of the largest magnitude (more than any render's count).
//
// This is a handful of instructions a sample (the first form, a 128-bit integer built with
// shifts and carries, tripled lavapipe's kernel compile time). Kernels that include this
// enable GL_EXT_shader_explicit_arithmetic_types_int64 (shaderInt64, which vk::Context
// requires). Turning a sum back into a float happens once, on the host (io/exact_film.h).
#ifndef LANTERN_SHARED_EXACT_SUM_H
#define LANTERN_SHARED_EXACT_SUM_H
#include "shared/math/prelude.h"

#ifdef __cplusplus
#include <glm/ext/vector_int2_sized.hpp>
#endif

#define EXACT_FRACTION_UNITS 1099511627776.0f // 2^40
#define EXACT_MAX_MAGNITUDE 1099511562240.0f  // the largest float below 2^40

SHARED_BEGIN

INLINE i64vec2 exact_add(i64vec2 a, i64vec2 b) { return a + b; }

// x, exactly (see the file's comment for the range).
INLINE i64vec2 exact_from_float(float x) {
    if (isnan(x) || isinf(x)) return i64vec2(0, 0);
    x = clamp(x, -EXACT_MAX_MAGNITUDE, EXACT_MAX_MAGNITUDE);
    float whole = trunc(x);
    return i64vec2(int64_t(whole), int64_t((x - whole) * EXACT_FRACTION_UNITS));
}

// A whole count n, exactly.
INLINE i64vec2 exact_from_count(uint n) { return i64vec2(int64_t(n), 0); }

INLINE void exact_accumulate(INOUT(i64vec2) sum, float x) { sum = sum + exact_from_float(x); }

SHARED_END
#endif
