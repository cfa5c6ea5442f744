// The `radiosity` section of `lantern bench`.
#pragma once

#include "bench.h"

namespace lantern::cli {

// Form factors with visibility per second on the GPU vs Embree (contour estimator and
// hemicube rows) on the Cornell box's patches, validated against each other first; solve
// times of Jacobi, Gauss-Seidel and progressive refinement; patch counts before and after
// adaptive subdivision; and the accuracy table: the closed-form form factors of
// analytic.md per method, and the Cornell box's mean against the path tracer.
void bench_radiosity(BenchEnv& env);

} // namespace lantern::cli
