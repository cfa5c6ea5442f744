// The scenes the traversal and BVH benchmarks run on: the Cornell box, the Stanford bunny
// and the teapot of ../shared/data/meshes (skipped with a note when absent), the bunny
// after two levels of Loop subdivision (about 1.1 M triangles, so the cost of growth shows),
// and every scene file given on the command line. --quick keeps the small ones.
#pragma once

#include "bench.h"

#include "render/flat_scene.h"

#include <memory>
#include <string>
#include <vector>

namespace lantern::cli {

struct BenchScene {
    std::string name;
    Scene scene;
    FlatScene flat;
};

// Loaded once per process (the sections share them).
const std::vector<std::unique_ptr<BenchScene>>& bench_scenes(const BenchOptions& options);

// ../shared/data, or options.shared_dir/data when given.
std::string bench_data_dir(const BenchOptions& options);

} // namespace lantern::cli
