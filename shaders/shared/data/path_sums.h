// The exact per-pixel sums of the path-tracing kernel (shared/math/exact_sum.h), shared by the
// kernel, its Embree twin and the host code that turns them into images (film/exact_film.h).
#ifndef LANTERN_SHARED_PATH_SUMS_H
#define LANTERN_SHARED_PATH_SUMS_H
#include "shared/math/prelude.h"

// Channel indices: radiance R, G, B, the sample count; then the AOVs: albedo R, G, B,
// camera-ray steps, normal X, Y, Z, depth. The GPU keeps the first PATH_SUM_BEAUTY of each
// pixel in its accumulation image and the rest in its AOV image.
#define PATH_SUM_RADIANCE 0u
#define PATH_SUM_COUNT 3u
#define PATH_SUM_ALBEDO 4u
#define PATH_SUM_STEPS 7u
#define PATH_SUM_NORMAL 8u
#define PATH_SUM_DEPTH 11u
#define PATH_SUM_BEAUTY 4u
#define PATH_SUM_CHANNELS 12u
#endif
