// The `tessellation` section of `lantern bench`: the Utah teapot's Bezier patches and a NURBS
// torus, each cut into about 10^6 triangles, on the GPU (kernels/bezier_tessellate.comp) and in C++ (the same
// shared code on all cores), the GPU's mesh validated against the C++ one first.
#pragma once

#include "bench.h"

namespace lantern::cli {

// scenes/geometry/teapot.bpt at 128 segments per patch edge (1,047,552 triangles; --quick:
// 16): ms and Mtriangles/s for the C++ tessellator (plan included, wall clock) and the GPU
// (wall clock: plan, pipeline, upload, kernels, read-back; and the kernels alone); then the
// demo's adaptive cut (half a pixel at its 256x192 camera): triangles and ms on both; then
// the NURBS demo's torus at 180 segments per knot span (1,036,800 triangles) likewise (the
// GPU's pipeline made once, outside the timings); and 64 metaballs polygonised at 256
// cells across by the notes' octree.
void bench_tessellation(BenchEnv& env);

} // namespace lantern::cli
