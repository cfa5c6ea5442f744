// The `ao` section of `lantern bench`: SSAO vs ray-traced AO at an equal sample count.
#pragma once

#include "bench.h"

namespace lantern::cli {

// SSAO milliseconds per 1920×1080 frame (kernel and blur) vs ray-traced AO with as many
// rays per pixel as SSAO has kernel samples, on the same device with GPU timestamps; the
// G-buffer both start from; and the mean absolute error of SSAO against ray-traced AO.
// Validates the GPU's ray-traced AO against the Embree reference first.
void bench_ao(BenchEnv& env);

} // namespace lantern::cli
