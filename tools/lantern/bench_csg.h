// The `csg` section of `lantern bench`: CSG shapes traced by ray intervals
// (shaders/shared/integrators/csg.h) on both backends, and against the same trees sphere
// traced as SDF objects.
#pragma once

#include "bench.h"

namespace lantern::cli {

// The CSG demo (scenes/geometry/csg-part.json at 128x96, its path integrator, 16 spp;
// --quick: 32x24, 1 spp): GPU and Embree ms per frame, the GPU image validated against
// Embree's first. Then the same scene with every CSG shape as an SDF object of the same
// tree (docs/csg.md: the nodes read both ways): its ms per frame on both backends, and the
// relative MSE between the SDF and the CSG images (Embree's, same seed).
void bench_csg(BenchEnv& env);

} // namespace lantern::cli
