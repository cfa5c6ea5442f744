// The `sdf` section of `lantern bench`: the SDF demo scenes (scenes/sdf) on both backends.
#pragma once

#include "bench.h"

namespace lantern::cli {

// Per demo scene, at its own integrator and spp (128×128; --quick: csg only, 32×32,
// 1 spp): the GPU's time per frame vs the Embree backend's, and the mean sphere-tracing
// steps of a camera ray (the 'steps' AOV; over all pixels, and over those whose ray
// marched). The GPU image is validated against Embree's first.
void bench_sdf(BenchEnv& env);

} // namespace lantern::cli
