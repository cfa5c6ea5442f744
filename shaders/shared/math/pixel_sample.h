// The camera ray of sample s of pixel (x, y), shared by every integrator that renders
// through the camera: Sobol-jittered inside the pixel, thin-lens on dimension DIM_LENS_U.
// Also brings what every such integrator adds its samples with: exact sums
// (shared/math/exact_sum.h) and the path tracer's channels of them.
#ifndef LANTERN_SHARED_PIXEL_SAMPLE_H
#define LANTERN_SHARED_PIXEL_SAMPLE_H
#include "shared/data/path_sums.h"
#include "shared/math/camera.h"
#include "shared/math/exact_sum.h"
#include "shared/math/rng.h"
#include "shared/math/sobol.h"

SHARED_BEGIN

// Returns the sample's RNG key; origin and dir receive its camera ray.
INLINE SampleKey pixel_sample_ray(FrameParams frame, uint x, uint y, uint s, OUT(vec3) origin,
                                  OUT(vec3) dir) {
    SampleKey key;
    key.pixel = y * frame.width + x;
    key.sample_index = s;
    key.seed = frame.seed;
    key.pad = 0u;
    vec2 film = vec2(float(x), float(y)) + pixel_jitter(key);
    camera_ray(frame, film, sample_2d(key, 0u, DIM_LENS_U), origin, dir);
    return key;
}

// A sample that is not finite counts as black.
INLINE vec3 finite_or_black(vec3 c) { return (any(isnan(c)) || any(isinf(c))) ? vec3(0.0f) : c; }

SHARED_END
#endif
