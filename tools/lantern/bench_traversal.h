// The traversal and BVH sections of `lantern bench` (registered in bench.cpp).
#pragma once

#include "bench.h"

namespace lantern::cli {

// BVH build time (ours vs Embree's high-quality builder), SAH cost, node counts, depth and
// bytes per triangle of every GPU layout, per scene.
void bench_bvh(BenchEnv& env);

// Mrays/s of every GPU layout (kernel and wall clock) and of Embree on all threads, on the
// primary, shadow and diffuse batches of every scene, with their ratios. A layout is timed
// only after it agrees with Embree on >= 99.99 % of every batch's rays.
void bench_traversal(BenchEnv& env);

} // namespace lantern::cli
