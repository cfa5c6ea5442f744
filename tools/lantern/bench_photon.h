// The `photon` section of `lantern bench`: photon mapping's three stages, GPU vs Embree.
#pragma once

#include "bench.h"

namespace lantern::cli {

// Photons traced per second, map build (Mphotons/s stored into the hashed grids) and
// gather queries (camera samples shaded from the maps) per second, on the Cornell box and
// the caustic scene, GPU (timestamps) vs the Embree twin (wall clock), with their ratios.
// Validates first that the two backends' maps and images agree.
void bench_photon(BenchEnv& env);

} // namespace lantern::cli
