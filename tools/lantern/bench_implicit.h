// The `implicit` section of `lantern bench`: an implicit surface traced directly
// (shaders/shared/geometry/implicit_trace.h) against the same surface polygonised at several
// resolutions, on both backends: ms per frame, the polygonisation's own time, and each
// polygonised image's error against the traced one.
#pragma once

#include "bench.h"

namespace lantern::cli {

// The traced shape of scenes/geometry/metaballs-traced.json alone (160x80, the path
// integrator, 16 spp; --quick: 40x20, 1 spp): traced, its GPU image validated against
// Embree's, then polygonised at 32, 64, 128 and 256 cells (--quick: 32): ms per frame on
// both backends (the render only), ms to polygonise (GPU kernels and C++), and the mean
// FLIP of Embree's polygonised image against Embree's traced one at the same seed (the
// geometry's error: the same random numbers drive both).
void bench_implicit(BenchEnv& env);

} // namespace lantern::cli
