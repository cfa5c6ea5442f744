// The canonical binary BVH (DESIGN decision 3): built once on the CPU, converted to each
// GPU node format. Node 0 is the root; an inner node's children are `first` and
// `first + 1`; a leaf holds `count` primitives at prim_order[first ..]. Every subtree's
// primitives form one contiguous range of prim_order.
#pragma once

#include "core/aabb.h"

#include <cstdint>
#include <vector>

namespace lantern {

struct BvhNode {
    Aabb bounds;
    uint32_t first = 0;
    uint32_t count = 0; // 0: inner node
    bool is_leaf() const { return count > 0; }
};

struct Bvh {
    std::vector<BvhNode> nodes;
    std::vector<uint32_t> prim_order; // leaf slots → input primitive index
    uint32_t depth = 0;
};

struct BvhBuildOptions {
    uint32_t max_leaf_size = 4;
    uint32_t max_depth = 56; // below shader::BVH_STACK_SIZE
    uint32_t bin_count = 32;
    float traversal_cost = 1.0f; // relative to one primitive test
    float intersection_cost = 1.0f;
    bool parallel = true; // tbb tasks for subtrees and binning of large ranges
};

// Binned SAH build (Wald 2007) over primitive boxes, on all cores. The result does not
// depend on the number of threads.
Bvh build_bvh(const std::vector<Aabb>& prim_bounds, const BvhBuildOptions& options = {});

// SAH cost of a built tree: expected traversal + intersection cost of a random ray that hits
// the root box, with the costs in `options`.
double bvh_sah_cost(const Bvh& bvh, const BvhBuildOptions& options = {});

// Leaves whose boxes are not empty (for statistics).
size_t bvh_leaf_count(const Bvh& bvh);

} // namespace lantern
